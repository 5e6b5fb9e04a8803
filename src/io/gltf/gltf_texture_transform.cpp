// Texture slots' uv sets and KHR_texture_transform (extension spec: uv' = T * R * S * uv).
#include "io/gltf/gltf_texture_transform.h"

#include <algorithm>
#include <cmath>

namespace lancer::gltf {
namespace {

Vec2 vec2_or(const tinygltf::Value& obj, const char* key, Vec2 fallback) {
  if (!obj.Has(key)) return fallback;
  const tinygltf::Value& a = obj.Get(key);
  if (!a.IsArray() || a.ArrayLen() != 2 || !a.Get(0).IsNumber() || !a.Get(1).IsNumber()) return fallback;
  return Vec2(float(a.Get(0).GetNumberAsDouble()), float(a.Get(1).GetNumberAsDouble()));
}

/// Applies the transform found in `extensions` (if any) to ref, texCoord override included.
void read_transform(const tinygltf::Value* transform, TextureRef& ref) {
  if (!transform || !transform->IsObject()) return;
  ref.mapping = texture_transform(*transform);
  if (transform->Has("texCoord") && transform->Get("texCoord").IsNumber()) {
    ref.texcoord = std::max(0, transform->Get("texCoord").GetNumberAsInt());
  }
}

}  // namespace

UvMapping texture_transform(const tinygltf::Value& t) {
  const Vec2 offset = vec2_or(t, "offset", Vec2(0.0f)), scale = vec2_or(t, "scale", Vec2(1.0f));
  double rotation = 0.0;
  if (t.Has("rotation") && t.Get("rotation").IsNumber()) rotation = t.Get("rotation").GetNumberAsDouble();
  const float c = float(std::cos(rotation)), s = float(std::sin(rotation));
  // T R S with R = [cos sin; -sin cos] (counter-clockwise in uv, whose v points down the image)
  UvMapping m;
  m.row_u = Vec3(c * scale.x, s * scale.y, offset.x);
  m.row_v = Vec3(-s * scale.x, c * scale.y, offset.y);
  return m;
}

TextureRef texture_ref(int index, int texcoord, const tinygltf::ExtensionMap& extensions) {
  TextureRef ref;
  ref.texture = index;
  ref.texcoord = std::max(0, texcoord);
  const auto it = extensions.find("KHR_texture_transform");
  read_transform(it == extensions.end() ? nullptr : &it->second, ref);
  return ref;
}

TextureRef texture_ref(const tinygltf::Value& info) {
  TextureRef ref;
  if (!info.IsObject()) return ref;
  if (info.Has("index") && info.Get("index").IsNumber()) ref.texture = info.Get("index").GetNumberAsInt();
  if (info.Has("texCoord") && info.Get("texCoord").IsNumber()) ref.texcoord = std::max(0, info.Get("texCoord").GetNumberAsInt());
  if (info.Has("extensions") && info.Get("extensions").Has("KHR_texture_transform")) {
    read_transform(&info.Get("extensions").Get("KHR_texture_transform"), ref);
  }
  return ref;
}

std::vector<int> assign_uv_sets(std::vector<TextureRef*> slots, bool& more_than_two) {
  std::vector<int> sets;
  for (const TextureRef* r : slots)
    if (r->texture >= 0) sets.push_back(r->texcoord);
  std::sort(sets.begin(), sets.end());
  sets.erase(std::unique(sets.begin(), sets.end()), sets.end());
  more_than_two = sets.size() > 2;
  if (more_than_two) sets.resize(2);
  for (TextureRef* r : slots) {
    const auto it = std::find(sets.begin(), sets.end(), r->texcoord);
    r->mapping.set = it == sets.end() ? 0 : uint8_t(it - sets.begin());
  }
  return sets;
}

}  // namespace lancer::gltf
