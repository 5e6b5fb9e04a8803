// glTF materials and textures to lancer's Pbr material (field by field in docs/gltf.md).
#include "io/gltf/gltf_context.h"
#include "io/gltf/gltf_images.h"
#include "lancer/core/error.h"
#include "lancer/core/log.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace lancer::gltf {
namespace {

WrapMode wrap_mode(int gl) {
  switch (gl) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return WrapMode::ClampToEdge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return WrapMode::MirroredRepeat;
    default: return WrapMode::Repeat;
  }
}

const tinygltf::Value* ext(const tinygltf::ExtensionMap& map, const char* name) {
  const auto it = map.find(name);
  return it == map.end() ? nullptr : &it->second;
}

void warn_texcoord(const Context& c, int texcoord, const std::string& used_by) {
  if (texcoord != 0) {
    warn_once("gltf-texcoord", fmt::format("{}: {} uses TEXCOORD_{}; lancer reads TEXCOORD_0 only", c.file, used_by, texcoord));
  }
}

void warn_texture_transform(const Context& c, const tinygltf::ExtensionMap& map, const std::string& used_by) {
  if (ext(map, "KHR_texture_transform")) {
    warn_once("gltf-texture-transform", fmt::format("{}: {}: KHR_texture_transform is not supported (ignored)", c.file, used_by));
  }
}

int ext_texture_index(const tinygltf::Value& obj, const char* key) {
  if (!obj.Has(key)) return -1;
  const tinygltf::Value& t = obj.Get(key);
  return t.Has("index") && t.Get("index").IsNumber() ? t.Get("index").GetNumberAsInt() : -1;
}

}  // namespace

std::string where(const Context& c, const char* array, int index, const std::string& name) {
  return name.empty() ? fmt::format("{}: {}[{}]", c.file, array, index) : fmt::format("{}: {}[{}] \"{}\"", c.file, array, index, name);
}

double ext_number(const tinygltf::Value& obj, const char* key, double fallback) {
  if (!obj.IsObject() || !obj.Has(key)) return fallback;
  const tinygltf::Value& v = obj.Get(key);
  return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

int32_t texture_for(Context& c, int gltf_texture, bool srgb, const std::string& used_by) {
  if (gltf_texture < 0) return -1;
  const auto key = std::make_pair(gltf_texture, srgb);
  if (auto it = c.textures.find(key); it != c.textures.end()) return it->second;
  if (size_t(gltf_texture) >= c.model.textures.size()) {
    throw SceneError(fmt::format("{}: {}: texture {} does not exist", c.file, used_by, gltf_texture));
  }
  const tinygltf::Texture& tex = c.model.textures[size_t(gltf_texture)];
  if (tex.source < 0 || size_t(tex.source) >= c.model.images.size()) {
    throw SceneError(fmt::format("{}: names image {}, which does not exist", where(c, "textures", gltf_texture, tex.name), tex.source));
  }
  const tinygltf::Image& image = c.model.images[size_t(tex.source)];
  Texture t = decode_image(image, srgb, where(c, "images", tex.source, image.name));
  if (tex.sampler >= 0 && size_t(tex.sampler) < c.model.samplers.size()) {
    const tinygltf::Sampler& s = c.model.samplers[size_t(tex.sampler)];
    t.wrap_u = wrap_mode(s.wrapS);
    t.wrap_v = wrap_mode(s.wrapT);
    t.nearest = s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST;
  }
  const int32_t id = int32_t(c.scene.textures.size());
  c.scene.textures.push_back(std::move(t));
  c.textures[key] = id;
  return id;
}

uint32_t material_for(Context& c, int index) {
  if (auto it = c.materials.find(index); it != c.materials.end()) return it->second;
  Material m;
  m.kind = MaterialKind::Pbr;
  m.back_face = BackFace::Cull;
  if (index >= 0) {
    if (size_t(index) >= c.model.materials.size()) {
      throw SceneError(fmt::format("{}: material {} does not exist ({} materials)", c.file, index, c.model.materials.size()));
    }
    const tinygltf::Material& g = c.model.materials[size_t(index)];
    const std::string at = where(c, "materials", index, g.name).substr(c.file.size() + 2);
    m.name = g.name.empty() ? fmt::format("gltf material {}", index) : g.name;
    const auto& pbr = g.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4) {
      m.albedo = Rgb(float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]), float(pbr.baseColorFactor[2]));
      m.alpha = float(pbr.baseColorFactor[3]);
    } else {
      m.albedo = Rgb(1.0f);
    }
    m.albedo_texture = texture_for(c, pbr.baseColorTexture.index, true, at + " baseColorTexture");
    warn_texcoord(c, pbr.baseColorTexture.texCoord, at + " baseColorTexture");
    warn_texture_transform(c, pbr.baseColorTexture.extensions, at);
    m.metallic = float(pbr.metallicFactor);
    m.roughness = float(pbr.roughnessFactor);
    m.metallic_roughness_texture = texture_for(c, pbr.metallicRoughnessTexture.index, false, at + " metallicRoughnessTexture");
    m.normal_texture = texture_for(c, g.normalTexture.index, false, at + " normalTexture");
    m.normal_scale = float(g.normalTexture.scale);
    if (g.emissiveFactor.size() == 3) {
      m.emission = Rgb(float(g.emissiveFactor[0]), float(g.emissiveFactor[1]), float(g.emissiveFactor[2]));
    }
    m.emission_texture = texture_for(c, g.emissiveTexture.index, true, at + " emissiveTexture");
    if (m.emission_texture >= 0 && !m.emits()) m.emission_texture = -1;  // a texture times black
    if (g.alphaMode == "MASK") m.alpha_mode = AlphaMode::Mask;
    else if (g.alphaMode == "BLEND") m.alpha_mode = AlphaMode::Blend;
    m.alpha_cutoff = float(g.alphaCutoff);
    m.back_face = g.doubleSided ? BackFace::Shade : BackFace::Cull;
    if (m.alpha_mode != AlphaMode::Opaque && m.alpha >= 1.0f && m.albedo_texture < 0) m.alpha_mode = AlphaMode::Opaque;

    if (const tinygltf::Value* e = ext(g.extensions, "KHR_materials_emissive_strength")) {
      m.emission *= float(ext_number(*e, "emissiveStrength", 1.0));
    }
    if (const tinygltf::Value* e = ext(g.extensions, "KHR_materials_ior")) m.ior = float(ext_number(*e, "ior", 1.5));
    if (!(m.ior >= 1.0f)) throw SceneError(fmt::format("{}: KHR_materials_ior ior {} must be >= 1", where(c, "materials", index, g.name), m.ior));
    if (const tinygltf::Value* e = ext(g.extensions, "KHR_materials_specular")) {
      m.specular_factor = float(ext_number(*e, "specularFactor", 1.0));
      if (e->Has("specularColorFactor") && e->Get("specularColorFactor").IsArray() && e->Get("specularColorFactor").ArrayLen() == 3) {
        const auto& a = e->Get("specularColorFactor");
        m.specular_color = Rgb(float(a.Get(0).GetNumberAsDouble()), float(a.Get(1).GetNumberAsDouble()), float(a.Get(2).GetNumberAsDouble()));
      }
      if (ext_texture_index(*e, "specularTexture") >= 0 || ext_texture_index(*e, "specularColorTexture") >= 0) {
        warn_once("gltf-specular-texture", fmt::format("{}: KHR_materials_specular textures are not supported (factors used)", c.file));
      }
    }
    if (const tinygltf::Value* e = ext(g.extensions, "KHR_materials_transmission")) {
      m.transmission = float(ext_number(*e, "transmissionFactor", 0.0));
      if (ext_texture_index(*e, "transmissionTexture") >= 0) {
        warn_once("gltf-transmission-texture", fmt::format("{}: transmissionTexture is not supported (transmissionFactor used)", c.file));
      }
    }
    if (const tinygltf::Value* e = ext(g.extensions, "KHR_materials_volume")) {
      m.thin_walled = !(ext_number(*e, "thicknessFactor", 0.0) > 0.0);
      const double distance = ext_number(*e, "attenuationDistance", std::numeric_limits<double>::infinity());
      Rgb color(1.0f);
      if (e->Has("attenuationColor") && e->Get("attenuationColor").IsArray() && e->Get("attenuationColor").ArrayLen() == 3) {
        const auto& a = e->Get("attenuationColor");
        color = Rgb(float(a.Get(0).GetNumberAsDouble()), float(a.Get(1).GetNumberAsDouble()), float(a.Get(2).GetNumberAsDouble()));
      }
      if (!m.thin_walled && std::isfinite(distance) && distance > 0.0) {
        for (int i = 0; i < 3; ++i) m.sigma_a[i] = float(-std::log(std::max(double(color[i]), 1e-12)) / distance);
      }
    }
    if (g.normalTexture.index >= 0) warn_texcoord(c, g.normalTexture.texCoord, at + " normalTexture");
  } else {
    m.name = "gltf default material";
    m.albedo = Rgb(1.0f);
    m.metallic = 1.0f;
    m.roughness = 1.0f;
  }
  const uint32_t id = uint32_t(c.scene.materials.size());
  c.scene.materials.push_back(m);
  c.materials[index] = id;
  return id;
}

}  // namespace lancer::gltf
