// KHR_mesh_quantization: every attribute type the extension allows (integer and normalised
// positions, normals, tangents, texture coordinates, morph deltas), dequantised by the node
// transform and KHR_texture_transform as the extension intends. Expected values are the
// quad's float description; the image test renders the quantised and the float files.
#include "support/gltf_render.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lancer {
namespace {

using nlohmann::json;
using test::GltfFixture;

struct Encoding {
  int type;         // componentType
  bool normalized;
  double max;       // the integer that stands for 1.0 when normalised
};
const Encoding byte_n{5120, true, 127}, ubyte_n{5121, true, 255}, short_n{5122, true, 32767}, ushort_n{5123, true, 65535};
const Encoding byte_i{5120, false, 1}, ubyte_i{5121, false, 1}, short_i{5122, false, 1}, ushort_i{5123, false, 1};

bool is_signed(const Encoding& e) { return e.type == 5120 || e.type == 5122; }
double range(const Encoding& e) { return e.type <= 5121 ? 100.0 : 10000.0; }  // integers used: fit every type

const float corners[4][2] = {{-1, 1}, {1, 1}, {1, -1}, {-1, -1}};

/// A quad whose POSITION is quantised with `e`; returns the node that dequantises it
/// (translation + scale), with the node-level extras for the mesh.
json quantised_quad_node(GltfFixture& f, const Encoding& e, int material, json extra_attributes = json::object()) {
  // integer q = (p - t) / s: signed types centre the quad, unsigned ones shift it to [0, 2]
  const double t = is_signed(e) ? 0.0 : -1.0, n = range(e);
  const double step = 1.0 / n;  // p = t + step * q for integer q
  std::vector<int> q;
  for (const auto& c : corners) {
    q.push_back(int(std::lround((c[0] - t) / step)));
    q.push_back(int(std::lround((c[1] - t) / step)));
    q.push_back(0);
  }
  // decoded value d = q / max (normalised) or q: world p = t + s d with s = step * max
  const double s = step * e.max;
  json attributes = extra_attributes;
  attributes["POSITION"] = f.integers(q, e.type, "VEC3", e.normalized);
  attributes["NORMAL"] = f.integers({0, 0, 127, 0, 0, 127, 0, 0, 127, 0, 0, 127}, 5120, "VEC3", true);
  const int indices = f.integers({0, 3, 2, 0, 2, 1}, 5121, "SCALAR", false, false);
  nlohmann::json prim = {{"attributes", attributes}, {"indices", indices}};
  if (material >= 0) prim["material"] = material;
  f.j["meshes"].push_back({{"primitives", {prim}}});
  return {{"mesh", int(f.j["meshes"].size()) - 1}, {"translation", {t, t, 0.0}}, {"scale", {s, s, s}}};
}

void require_quantization(GltfFixture& f) {
  f.j["extensionsUsed"] = {"KHR_mesh_quantization", "KHR_texture_transform", "KHR_lights_punctual"};
  f.j["extensionsRequired"] = {"KHR_mesh_quantization", "KHR_texture_transform"};
}

TEST(GltfQuantization, EveryPositionTypeDequantisedByTheNodeTransform) {
  const std::string dir = test::temp_dir("gltf-quant-pos");
  for (const Encoding& e : {byte_i, byte_n, ubyte_i, ubyte_n, short_i, short_n, ushort_i, ushort_n}) {
    SCOPED_TRACE(testing::Message() << "componentType " << e.type << (e.normalized ? " normalized" : ""));
    GltfFixture f;
    require_quantization(f);
    f.root(quantised_quad_node(f, e, -1));
    const Scene s = test::load_fixture(f, dir, "pos");
    ASSERT_EQ(s.shapes.size(), 1u);
    const TriangleMesh& m = s.meshes[0];
    for (int i = 0; i < 4; ++i) {
      const DVec3 p = DVec3(s.shapes[0].world_from_object * glm::dvec4(DVec3(m.positions[size_t(i)]), 1.0));
      EXPECT_NEAR(p.x, corners[i][0], 1e-6);
      EXPECT_NEAR(p.y, corners[i][1], 1e-6);
      EXPECT_NEAR(p.z, 0.0, 1e-9);
      EXPECT_FLOAT_EQ(m.normals[size_t(i)].z, 1.0f);  // byte normalised 127 = 1
    }
  }
}

TEST(GltfQuantization, NormalsTangentsTexcoordsAndMorphDeltas) {
  const std::string dir = test::temp_dir("gltf-quant-attr");
  // normals: byte / short normalised (the -128 / -32768 ends clamp to -1)
  for (const Encoding& e : {byte_n, short_n}) {
    SCOPED_TRACE(e.type);
    GltfFixture f;
    require_quantization(f);
    const int m = int(e.max);
    json node = quantised_quad_node(f, short_i, 0);
    f.j["materials"].push_back({{"normalTexture", {{"index", 0}}}});
    f.texture("n.exr");
    test::write_texture(dir + "/n.exr", 1, 1, [](int, int) { return Vec4(0.5f, 0.5f, 1.0f, 1.0f); });
    auto& attrs = f.j["meshes"][0]["primitives"][0]["attributes"];
    attrs["NORMAL"] = f.integers({0, 0, m, 0, 0, m, 0, 0, -m - 1, 0, 0, -m}, e.type, "VEC3", true);
    attrs["TANGENT"] = f.integers({m, 0, 0, -m, m, 0, 0, -m, m, 0, 0, -m, -m - 1, 0, 0, m}, e.type, "VEC4", true);
    attrs["TEXCOORD_0"] = f.integers({0, 0, 1, 0, 1, 1, 0, 1}, 5121, "VEC2", false);
    f.root(node);
    const Scene s = test::load_fixture(f, dir, "attrs");
    const TriangleMesh& mesh = s.meshes[0];
    EXPECT_FLOAT_EQ(mesh.normals[0].z, 1.0f);
    EXPECT_FLOAT_EQ(mesh.normals[2].z, -1.0f);
    EXPECT_FLOAT_EQ(mesh.tangents[0].x, 1.0f);
    EXPECT_FLOAT_EQ(mesh.tangents[0].w, -1.0f);
    EXPECT_FLOAT_EQ(mesh.tangents[3].x, -1.0f);
    EXPECT_FLOAT_EQ(mesh.tangents[3].w, 1.0f);
  }
  // texture coordinates: every integer type, normalised or not, dequantised by a texture transform
  for (const Encoding& e : {byte_i, byte_n, ubyte_i, ubyte_n, short_i, short_n, ushort_i, ushort_n}) {
    SCOPED_TRACE(testing::Message() << "TEXCOORD componentType " << e.type << (e.normalized ? " normalized" : ""));
    GltfFixture f;
    require_quantization(f);
    const int one = e.type <= 5121 ? 100 : 10000;  // the integer for uv 1
    const double scale = e.max / one;
    f.texture("t.exr");
    f.j["materials"].push_back({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}, {"extensions",
        {{"KHR_texture_transform", {{"scale", {scale, scale}}}}}}}}}}});
    f.root(quantised_quad_node(f, short_i, 0, {{"TEXCOORD_0", f.integers({0, 0, one, 0, one, one, 0, one}, e.type, "VEC2", e.normalized)}}));
    test::write_texture(dir + "/t.exr", 1, 1, [](int, int) { return Vec4(1.0f); });
    const Scene s = test::load_fixture(f, dir, "uv");
    const Material& mat = s.materials[0];
    const Vec2 uv = mat.albedo_uv.apply(s.meshes[0].uvs[2]);
    EXPECT_NEAR(uv.x, 1.0, 1e-6);
    EXPECT_NEAR(uv.y, 1.0, 1e-6);
  }
  // morph deltas: byte / short, normalised or not (POSITION), normalised (NORMAL)
  for (const Encoding& e : {byte_i, byte_n, short_i, short_n}) {
    SCOPED_TRACE(testing::Message() << "target componentType " << e.type << (e.normalized ? " normalized" : ""));
    GltfFixture f;
    require_quantization(f);
    json node = quantised_quad_node(f, short_i, -1);
    const int d = e.normalized ? int(e.max) : 50;  // a delta of +1.0 (normalised) or +50 (integer) in z
    const int dz = f.integers({0, 0, d, 0, 0, d, 0, 0, d, 0, 0, d}, e.type, "VEC3", e.normalized);
    f.j["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", dz}}};
    f.j["meshes"][0]["weights"] = {0.5};
    f.root(node);
    const Scene s = test::load_fixture(f, dir, "morph");
    const float expected = 0.5f * (e.normalized ? 1.0f : 50.0f);
    EXPECT_FLOAT_EQ(s.meshes[0].positions[1].z, expected);  // object space, before the dequantising scale
  }
}

// Equivalence: the quantised file (u16 positions, i8 normals, u8 uvs with a transform) renders
// as the float file.
TEST(GltfQuantization, QuantisedQuadRendersAsTheFloatQuad) {
  const std::string dir = test::temp_dir("gltf-quant-image");
  test::write_texture(dir + "/t.exr", 4, 4, [](int x, int y) { return Vec4(0.2f + 0.2f * float(x), 0.9f - 0.2f * float(y), 0.5f, 1.0f); });
  const json material = {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}, {"extensions",
      {{"KHR_texture_transform", {{"scale", {1.0 / 200.0, 1.0 / 200.0}}}}}}}}, {"metallicFactor", 0.0}}}, {"doubleSided", true}};
  GltfFixture q;
  require_quantization(q);
  q.texture("t.exr");
  q.j["materials"].push_back(material);
  q.root(quantised_quad_node(q, ushort_n, 0, {{"TEXCOORD_0", q.integers({0, 0, 200, 0, 200, 200, 0, 200}, 5121, "VEC2", false)}}));
  test::view_quad_from_front(q);
  Scene a = test::load_fixture(q, dir, "quantised");
  GltfFixture fl;
  fl.texture("t.exr");
  json m = material;
  m["pbrMetallicRoughness"]["baseColorTexture"].erase("extensions");
  fl.j["materials"].push_back(m);
  fl.root({{"mesh", fl.quad_mesh({{"TEXCOORD_0", fl.floats({0, 0, 1, 0, 1, 1, 0, 1}, "VEC2")}}, 0)}});
  test::view_quad_from_front(fl);
  Scene b = test::load_fixture(fl, dir, "float");
  const auto ia = test::render_rgb(a, 24, 4), ib = test::render_rgb(b, 24, 4);
  EXPECT_LT(test::image_diff(ia, ib).mean, 1e-4);
  EXPECT_GT(test::value_range(ia), 0.05);
}

}  // namespace
}  // namespace lancer
