// Texture slots: KHR_texture_transform (offset, rotation, scale, texCoord override) and any
// TEXCOORD_n on every slot (base colour, metallic-roughness, normal, emissive, transmission).
// The image tests are equivalences: a slot with a transform renders as the same slot with
// untransformed lookups on uvs that were transformed in the file (the extension's formula,
// written out here, not lancer's); they fail when a slot ignores its transform or uv set.
#include "lancer/core/error.h"
#include "support/gltf_render.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace lancer {
namespace {

using nlohmann::json;
using test::GltfFixture;

const std::vector<float> corner_uvs = {0, 0, 1, 0, 1, 1, 0, 1};  // top-left, top-right, bottom-right, bottom-left

struct Transform {
  float ox = 0.3f, oy = -0.2f, rotation = 0.7f, sx = 1.7f, sy = 0.6f;
  json ext() const { return {{"offset", {ox, oy}}, {"rotation", rotation}, {"scale", {sx, sy}}}; }
  /// The extension's T(offset) R(rotation) S(scale) applied to each (u, v).
  std::vector<float> apply(const std::vector<float>& uv) const {
    std::vector<float> out;
    const double c = std::cos(double(rotation)), s = std::sin(double(rotation));
    for (size_t i = 0; i + 1 < uv.size(); i += 2) {
      const double u = sx * uv[i], v = sy * uv[i + 1];
      out.push_back(float(c * u + s * v + ox));
      out.push_back(float(-s * u + c * v + oy));
    }
    return out;
  }
};

/// A colourful 8 x 8 texture (also a valid normal map: z stays largest).
std::string pattern_texture(const std::string& dir) {
  const std::string path = dir + "/pattern.exr";
  if (!std::filesystem::exists(path)) {
    test::write_texture(path, 8, 8, [](int x, int y) {
      return Vec4(float((x * 37 + y * 11) % 8) / 7.0f * 0.6f + 0.2f, float((x * 5 + y * 23) % 8) / 7.0f * 0.6f + 0.2f,
                  ((x + y) % 2) ? 0.9f : 0.7f, 1.0f);
    });
  }
  return "pattern.exr";
}

/// A material with the pattern on `slot`, textureInfo `info` ({"index": ...} added).
json material_for_slot(const std::string& slot, json info, int texture) {
  info["index"] = texture;
  json m = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.8, 0.8, 1}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.6}}},
            {"doubleSided", true}};
  if (slot != "metallicRoughnessTexture") m["extensions"]["KHR_materials_specular"] = {{"specularFactor", 0.0}};
  if (slot == "baseColorTexture") m["pbrMetallicRoughness"][slot] = info;
  if (slot == "metallicRoughnessTexture") {
    m["pbrMetallicRoughness"]["metallicFactor"] = 1.0;
    m["pbrMetallicRoughness"]["roughnessFactor"] = 1.0;
    m["pbrMetallicRoughness"][slot] = info;
  }
  if (slot == "normalTexture") m[slot] = info;
  if (slot == "emissiveTexture") {
    m[slot] = info;
    m["emissiveFactor"] = {1, 1, 1};
  }
  if (slot == "transmissionTexture") m["extensions"]["KHR_materials_transmission"] = {{"transmissionFactor", 1.0}, {slot, info}};
  return m;
}

/// The lit quad with the given uv attributes and material (the pattern is texture 0).
std::vector<float> render_quad(const std::string& dir, const std::string& name, const json& material,
                               const std::vector<float>& uv0, const std::vector<float>& uv1 = {}) {
  GltfFixture f;
  f.texture(pattern_texture(dir));
  f.j["materials"].push_back(material);
  json attributes = {{"TEXCOORD_0", f.floats(uv0, "VEC2")}};
  if (!uv1.empty()) attributes["TEXCOORD_1"] = f.floats(uv1, "VEC2");
  f.j["extensionsUsed"] = {"KHR_texture_transform", "KHR_lights_punctual", "KHR_materials_transmission", "KHR_materials_specular"};
  f.j["extensionsRequired"] = {"KHR_texture_transform"};
  f.root({{"mesh", f.quad_mesh(attributes, 0)}});
  test::view_quad_from_front(f);
  Scene s = test::load_fixture(f, dir, name);
  return test::render_rgb(s, 32, 4);
}

/// The same with a material that has the pattern on `slot` only, textureInfo `info`.
std::vector<float> render_quad(const std::string& dir, const std::string& name, const std::string& slot, const json& info,
                               const std::vector<float>& uv0, const std::vector<float>& uv1 = {}) {
  return render_quad(dir, name, material_for_slot(slot, info, 0), uv0, uv1);
}

const char* const slots[] = {"baseColorTexture", "metallicRoughnessTexture", "normalTexture", "emissiveTexture", "transmissionTexture"};

// Equivalence (independent description): transform on the slot == transformed uvs in the file.
TEST(GltfTextureTransform, EverySlotRendersAsUvsTransformedInTheFile) {
  const std::string dir = test::temp_dir("gltf-ktt");
  const Transform t;
  for (const std::string slot : slots) {
    SCOPED_TRACE(slot);
    const auto a = render_quad(dir, slot + "-a", slot, {{"extensions", {{"KHR_texture_transform", t.ext()}}}}, corner_uvs);
    const auto b = render_quad(dir, slot + "-b", slot, json::object(), t.apply(corner_uvs));
    const auto plain = render_quad(dir, slot + "-c", slot, json::object(), corner_uvs);
    const test::ImageDiff d = test::image_diff(a, b);
    EXPECT_LT(d.mean, 1e-4);
    EXPECT_LT(d.max, 5e-3);
    EXPECT_GT(test::value_range(a), 0.05);              // the pattern shows
    EXPECT_GT(test::image_diff(a, plain).mean, 5e-3);   // and the transform moved it
  }
}

// Equivalence: the transform's texCoord overrides the textureInfo's; any TEXCOORD_n on any slot.
TEST(GltfTextureTransform, TexCoordOverrideAndSecondUvSetOnEverySlot) {
  const std::string dir = test::temp_dir("gltf-texcoord");
  const Transform t;
  const std::vector<float> junk = {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f};
  for (const std::string slot : slots) {
    SCOPED_TRACE(slot);
    json override_info = {{"texCoord", 0}, {"extensions", {{"KHR_texture_transform", t.ext()}}}};
    override_info["extensions"]["KHR_texture_transform"]["texCoord"] = 1;
    const auto a = render_quad(dir, slot + "-override", slot, override_info, junk, corner_uvs);
    const auto b = render_quad(dir, slot + "-set1", slot, {{"texCoord", 1}}, junk, t.apply(corner_uvs));
    const auto ref = render_quad(dir, slot + "-set0", slot, json::object(), t.apply(corner_uvs));
    EXPECT_LT(test::image_diff(a, ref).mean, 1e-4);
    EXPECT_LT(test::image_diff(b, ref).mean, 1e-4);
    EXPECT_LT(test::image_diff(b, ref).max, 5e-3);
    EXPECT_GT(test::value_range(ref), 0.05);
  }
}

// Equivalence: a material reading two uv sets (base colour TEXCOORD_0, emissive TEXCOORD_1)
// renders as the same material reading both from TEXCOORD_0 with the second set's values
// produced by a transform.
TEST(GltfTextureTransform, TwoUvSetsOnOneMaterial) {
  const std::string dir = test::temp_dir("gltf-two-sets");
  const Transform t;
  json two = material_for_slot("baseColorTexture", json::object(), 0);
  two["emissiveTexture"] = {{"index", 0}, {"texCoord", 1}};
  two["emissiveFactor"] = {0.5, 0.5, 0.5};
  json one = two;
  one["emissiveTexture"] = {{"index", 0}, {"extensions", {{"KHR_texture_transform", t.ext()}}}};
  const auto a = render_quad(dir, "two", two, corner_uvs, t.apply(corner_uvs));
  const auto b = render_quad(dir, "one", one, corner_uvs);
  const auto swapped = render_quad(dir, "swapped", two, t.apply(corner_uvs), corner_uvs);
  EXPECT_LT(test::image_diff(a, b).mean, 1e-4);
  EXPECT_GT(test::image_diff(a, swapped).mean, 5e-3);  // the sets are not interchangeable here
}

// Equivalence: given tangents (for the raw uvs) are re-expressed for a rotated and mirrored
// normal map, so it shades as generated tangents on pre-transformed uvs do.
TEST(GltfTextureTransform, GivenTangentsFollowARotatedNormalMap) {
  const std::string dir = test::temp_dir("gltf-ktt-tangent");
  Transform t;
  t.sx = -1.3f;  // mirrored as well as rotated
  GltfFixture f;
  const int tex = f.texture(pattern_texture(dir));
  f.j["materials"].push_back(material_for_slot("normalTexture", {{"extensions", {{"KHR_texture_transform", t.ext()}}}}, tex));
  // +u runs along +x, +v along -y on this quad. glTF's bitangent B = w cross(N, T) points to the
  // image's top (decreasing v, the normal map's +Y, as Blender's exporter writes it): T = +x,
  // B = +y = w cross(+z, +x) with w = +1
  const int tangents = f.floats({1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}, "VEC4");
  f.root({{"mesh", f.quad_mesh({{"TEXCOORD_0", f.floats(corner_uvs, "VEC2")}, {"TANGENT", tangents}}, 0)}});
  test::view_quad_from_front(f);
  Scene s = test::load_fixture(f, dir, "given");
  const auto a = test::render_rgb(s, 32, 4);
  const auto b = render_quad(dir, "generated", "normalTexture", json::object(), t.apply(corner_uvs));
  EXPECT_LT(test::image_diff(a, b).mean, 2e-4);
  EXPECT_GT(test::value_range(a), 0.05);
}

TEST(GltfTextureTransform, LoaderMapsTransformTexCoordAndTransmissionTexture) {
  const std::string dir = test::temp_dir("gltf-ktt-loader");
  GltfFixture f;
  const int tex = f.texture(pattern_texture(dir));
  // base colour on TEXCOORD_2, emissive on TEXCOORD_0, transmission on TEXCOORD_2 with a transform
  json m = material_for_slot("transmissionTexture", {{"texCoord", 2}, {"extensions", {{"KHR_texture_transform", {{"offset", {0.25, 0.5}}}}}}}, tex);
  m["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", tex}, {"texCoord", 2}};
  m["emissiveTexture"] = {{"index", tex}};
  m["emissiveFactor"] = {1, 1, 1};
  f.j["materials"].push_back(m);
  const std::vector<float> uv2 = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f};
  f.root({{"mesh", f.quad_mesh({{"TEXCOORD_0", f.floats(corner_uvs, "VEC2")}, {"TEXCOORD_2", f.floats(uv2, "VEC2")}}, 0)}});
  f.j["extensionsRequired"] = {"KHR_texture_transform", "KHR_materials_transmission"};
  const Scene s = test::load_fixture(f, dir, "loader");
  const Material& mat = s.materials[0];
  EXPECT_GE(mat.transmission_texture, 0);
  EXPECT_EQ(mat.emission_uv.set, 0);        // TEXCOORD_0: the lower set
  EXPECT_EQ(mat.albedo_uv.set, 1);          // TEXCOORD_2 is read into uvs1
  EXPECT_EQ(mat.transmission_uv.set, 1);
  EXPECT_EQ(mat.transmission_uv.apply(Vec2(0.5f, 0.5f)), Vec2(0.75f, 1.0f));
  EXPECT_TRUE(mat.albedo_uv.is_identity());
  const TriangleMesh& mesh = s.meshes[0];
  ASSERT_EQ(mesh.uvs1.size(), 4u);
  EXPECT_EQ(mesh.uvs1[2], Vec2(0.5f, 0.6f));
  EXPECT_EQ(mesh.uvs[1], Vec2(1.0f, 0.0f));
}

// The Khronos MultiUVTest (when ../shared/gltf-assets is present): the base colour reads
// TEXCOORD_0, the emissive logo TEXCOORD_1; uvs1 holds the file's TEXCOORD_1 floats.
TEST(GltfTextureTransform, MultiUvTestSelectsTheSecondSetForTheEmissiveTexture) {
  const std::filesystem::path file = std::filesystem::path(LANCER_SOURCE_DIR) / ".." / "shared" / "gltf-assets" / "MultiUVTest" / "glTF" / "MultiUVTest.gltf";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is absent";
  const Scene s = load_gltf(file.string());
  ASSERT_EQ(s.meshes.size(), 1u);
  const Material& m = s.materials[s.shapes[0].material];
  EXPECT_EQ(m.albedo_uv.set, 0);
  EXPECT_EQ(m.emission_uv.set, 1);
  // TEXCOORD_1 straight from the file: accessor 5, floats
  const json j = json::parse(std::ifstream(file));
  const json& a = j["accessors"][5];
  const json& v = j["bufferViews"][a["bufferView"].get<int>()];
  std::ifstream bin(file.parent_path() / j["buffers"][0]["uri"].get<std::string>(), std::ios::binary);
  bin.seekg(v.value("byteOffset", 0) + a.value("byteOffset", 0));
  std::vector<float> uv1(a["count"].get<size_t>() * 2);
  bin.read(reinterpret_cast<char*>(uv1.data()), std::streamsize(uv1.size() * 4));
  ASSERT_EQ(s.meshes[0].uvs1.size(), uv1.size() / 2);
  for (size_t i = 0; i < s.meshes[0].uvs1.size(); ++i) {
    EXPECT_EQ(s.meshes[0].uvs1[i], Vec2(uv1[2 * i], uv1[2 * i + 1]));
  }
  EXPECT_NE(s.meshes[0].uvs, s.meshes[0].uvs1);
}

}  // namespace
}  // namespace lancer
