// Morph targets: POSITION, NORMAL and TANGENT deltas, default weights (mesh.weights, overridden
// by node.weights), animated weights at the frame time and over the shutter (vertex motion),
// sparse targets. Expected values are base + sum w_i delta_i worked out here; the image test
// renders weight 1 on a target against a mesh with the target's positions.
#include "lancer/render/renderer.h"
#include "support/gltf_render.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace lancer {
namespace {

using nlohmann::json;
using test::GltfFixture;

// the quad's corners (top-left, top-right, bottom-right, bottom-left) moved by two targets:
// target 0 pulls the top-right corner towards the camera, target 1 shifts everything right
const std::vector<float> delta0 = {0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0};
const std::vector<float> delta1 = {0.5f, 0, 0, 0.5f, 0, 0, 0.5f, 0, 0, 0.5f, 0, 0};

GltfFixture morphed_quad(const json& mesh_weights, const json& node_weights, bool animate = false) {
  GltfFixture f;
  f.j["materials"].push_back({{"pbrMetallicRoughness", {{"baseColorFactor", {0.6, 0.7, 0.8, 1}}, {"metallicFactor", 0.0}}}, {"doubleSided", true}});
  f.quad_mesh({}, 0);
  auto& prim = f.j["meshes"][0]["primitives"][0];
  const int t0 = f.floats(delta0, "VEC3"), t1 = f.floats(delta1, "VEC3");
  const int n0 = f.floats({0, 0, 0, 0.6f, 0, -1, 0, 0, 0, 0, 0, 0}, "VEC3");  // target 0 also tilts vertex 1's normal
  prim["targets"] = json::array({{{"POSITION", t0}, {"NORMAL", n0}}, {{"POSITION", t1}}});
  if (!mesh_weights.is_null()) f.j["meshes"][0]["weights"] = mesh_weights;
  json node = {{"mesh", 0}};
  if (!node_weights.is_null()) node["weights"] = node_weights;
  f.root(node);
  if (animate) {
    // weights (0, 0) at t = 0 to (1, 0.5) at t = 1, then (1, 1) at t = 2
    const int in = f.floats({0, 1, 2}, "SCALAR"), out = f.floats({0, 0, 1, 0.5f, 1, 1}, "SCALAR");
    json animation;
    animation["samplers"] = json::array({{{"input", in}, {"output", out}}});
    animation["channels"] = json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}});
    f.j["animations"] = json::array({animation});
  }
  return f;
}

/// base + w0 delta0 + w1 delta1 for vertex i.
Vec3 expected(size_t i, float w0, float w1) {
  const float base[4][2] = {{-1, 1}, {1, 1}, {1, -1}, {-1, -1}};
  return Vec3(base[i][0] + w0 * delta0[3 * i] + w1 * delta1[3 * i], base[i][1] + w0 * delta0[3 * i + 1] + w1 * delta1[3 * i + 1],
              w0 * delta0[3 * i + 2] + w1 * delta1[3 * i + 2]);
}

void expect_morphed(const std::vector<Vec3>& got, float w0, float w1) {
  ASSERT_EQ(got.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    SCOPED_TRACE(i);
    const Vec3 e = expected(i, w0, w1);
    EXPECT_NEAR(got[i].x, e.x, 1e-6);
    EXPECT_NEAR(got[i].y, e.y, 1e-6);
    EXPECT_NEAR(got[i].z, e.z, 1e-6);
  }
}

TEST(GltfMorph, DefaultWeightsFromTheMeshOrTheNode) {
  const std::string dir = test::temp_dir("gltf-morph");
  expect_morphed(test::load_fixture(morphed_quad(json::array({0.5, 0.25}), nullptr), dir, "mesh").meshes[0].positions, 0.5f, 0.25f);
  expect_morphed(test::load_fixture(morphed_quad(json::array({0.5, 0.25}), json::array({1.0, 0.0})), dir, "node").meshes[0].positions, 1.0f, 0.0f);
  expect_morphed(test::load_fixture(morphed_quad(nullptr, nullptr), dir, "none").meshes[0].positions, 0.0f, 0.0f);
  // normals get the weighted NORMAL deltas, renormalised: (0, 0, 1) + 0.5 (0.6, 0, -1)
  const Scene s = test::load_fixture(morphed_quad(json::array({0.5, 0.0}), nullptr), dir, "normal");
  const Vec3 n = glm::normalize(Vec3(0.3f, 0.0f, 0.5f));
  EXPECT_NEAR(s.meshes[0].normals[1].x, n.x, 1e-6);
  EXPECT_NEAR(s.meshes[0].normals[1].z, n.z, 1e-6);
  // tangents (read for a normal map) get the TANGENT deltas: (1, 0, 0) + 0.5 (-1, 1, 0), renormalised
  GltfFixture t = morphed_quad(json::array({0.5, 0.0}), nullptr);
  const std::string dir2 = dir + "/t";
  std::filesystem::create_directories(dir2);
  test::write_texture(dir2 + "/n.exr", 1, 1, [](int, int) { return Vec4(0.5f, 0.5f, 1.0f, 1.0f); });
  t.texture("n.exr");
  t.j["materials"][0]["normalTexture"] = {{"index", 0}};
  auto& prim = t.j["meshes"][0]["primitives"][0];
  prim["attributes"]["TANGENT"] = t.floats({1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}, "VEC4");
  prim["attributes"]["TEXCOORD_0"] = t.floats({0, 0, 1, 0, 1, 1, 0, 1}, "VEC2");
  prim["targets"][0]["TANGENT"] = t.floats({-1, 1, 0, -1, 1, 0, -1, 1, 0, -1, 1, 0}, "VEC3");
  const Scene st = test::load_fixture(t, dir2, "tangent");
  EXPECT_NEAR(st.meshes[0].tangents[2].x, std::sqrt(0.5f), 1e-6);
  EXPECT_NEAR(st.meshes[0].tangents[2].y, std::sqrt(0.5f), 1e-6);
  EXPECT_EQ(st.meshes[0].tangents[2].w, 1.0f);
}

TEST(GltfMorph, AnimatedWeightsAtTheFrameTimeAndOverTheShutter) {
  const std::string dir = test::temp_dir("gltf-morph-anim");
  GltfOptions at;
  at.shutter_open = at.shutter_close = 1.5;  // halfway between (1, 0.5) and (1, 1)
  expect_morphed(test::load_fixture(morphed_quad(nullptr, nullptr, true), dir, "at", at).meshes[0].positions, 1.0f, 0.75f);
  GltfOptions blur;
  blur.shutter_open = 0.0;
  blur.shutter_close = 2.0;
  Scene b = test::load_fixture(morphed_quad(nullptr, nullptr, true), dir, "blur", blur);
  const TriangleMesh& m = b.meshes[0];
  ASSERT_EQ(m.motion_positions.size(), 9u);
  expect_morphed(m.motion_positions[0], 0.0f, 0.0f);
  expect_morphed(m.motion_positions[2], 0.5f, 0.25f);  // t = 0.5
  expect_morphed(m.motion_positions[6], 1.0f, 0.75f);  // t = 1.5
  expect_morphed(m.motion_positions[8], 1.0f, 1.0f);
  b.render.width = b.render.height = 16;
  b.render.spp = 4;
  b.commit();
  EXPECT_TRUE(b.has_motion());
  EXPECT_EQ(render_image(b, render_options_for(b.render)).counts.nonfinite_samples, 0u);
}

// Vertex motion (weights) inside rigid motion (the node's translation) over the same shutter:
// the hit point at a time is the morphed vertex moved by the node, as the two motions compose.
TEST(GltfMorph, MorphedMeshOnAMovingNode) {
  const std::string dir = test::temp_dir("gltf-morph-moving");
  GltfFixture f = morphed_quad(nullptr, nullptr, true);
  const int in = f.floats({0, 2}, "SCALAR"), out = f.floats({0, 0, 0, 4, 0, 0}, "VEC3");
  f.j["animations"][0]["samplers"].push_back({{"input", in}, {"output", out}});
  f.j["animations"][0]["channels"].push_back({{"sampler", 1}, {"target", {{"node", 0}, {"path", "translation"}}}});
  GltfOptions blur;
  blur.shutter_close = 2.0;
  Scene s = test::load_fixture(f, dir, "moving", blur);
  ASSERT_EQ(s.shapes[0].motion.size(), 9u);
  ASSERT_EQ(s.meshes[0].motion_positions.size(), 9u);
  s.render.width = s.render.height = 16;
  s.render.spp = 2;
  s.commit();
  // a ray at t = 1 (normalised 0.5) down onto where the bottom-left corner region is then:
  // weights (1, 0.5) put it at x = -1 + 0.25, and the node at x + 2
  Ray r;
  r.o = Vec3(Vec3(-0.5f + 2.25f, -0.5f, 5.0f) - Vec3(s.render_origin()));
  r.d = Vec3(0, 0, -1);
  r.time = 0.5f;
  SurfaceInteraction si;
  ASSERT_TRUE(s.intersect(r, si));
  EXPECT_NEAR(double(si.p.x) + s.render_origin().x, 1.75, 1e-4);
  r.o.x -= 1.75f;  // x = 0: inside the quad at rest, left of it at t = 1
  EXPECT_FALSE(s.intersect(r, si));
}

TEST(GltfMorph, SparseTargetAndAMeshOnTwoNodesWithTheirOwnWeights) {
  const std::string dir = test::temp_dir("gltf-morph-sparse");
  GltfFixture f = morphed_quad(json::array({0.0, 0.0}), json::array({1.0, 0.0}));
  // target 1 as a sparse accessor with no buffer view: only vertex 3 moves, by (0, -2, 0)
  const uint8_t idx[] = {3};
  const float val[] = {0, -2, 0};
  const int iv = f.view(idx, 1), vv = f.view(val, sizeof val);
  const int sparse = f.accessor({{"componentType", 5126}, {"count", 4}, {"type", "VEC3"},
                                 {"sparse", {{"count", 1}, {"indices", {{"bufferView", iv}, {"componentType", 5121}}}, {"values", {{"bufferView", vv}}}}}});
  f.j["meshes"][0]["primitives"][0]["targets"][1]["POSITION"] = sparse;
  f.root({{"mesh", 0}, {"weights", {0.0, 0.5}}, {"translation", {3, 0, 0}}});
  const Scene s = test::load_fixture(f, dir, "sparse");
  ASSERT_EQ(s.meshes.size(), 2u);  // one mesh per node: the weights differ
  EXPECT_FLOAT_EQ(s.meshes[0].positions[1].z, 1.0f);
  EXPECT_EQ(s.meshes[0].positions[3], Vec3(-1, -1, 0));
  EXPECT_EQ(s.meshes[1].positions[3], Vec3(-1, -2, 0));
  EXPECT_EQ(s.meshes[1].positions[1], Vec3(1, 1, 0));
}

// Equivalence: weight 1 on a target == a mesh with the target's positions.
TEST(GltfMorph, WeightOneRendersAsTheTargetPositions) {
  const std::string dir = test::temp_dir("gltf-morph-image");
  GltfFixture a = morphed_quad(json::array({1.0, 0.0}), nullptr);
  a.j["meshes"][0]["primitives"][0]["targets"][0].erase("NORMAL");
  test::view_quad_from_front(a);
  GltfFixture b;
  b.j["materials"] = a.j["materials"];
  std::vector<float> target;
  for (size_t i = 0; i < 4; ++i) {
    const Vec3 p = expected(i, 1.0f, 0.0f);
    target.insert(target.end(), {p.x, p.y, p.z});
  }
  b.quad_mesh({}, 0);
  b.j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = b.floats(target, "VEC3");
  b.root({{"mesh", 0}});
  test::view_quad_from_front(b);
  Scene sa = test::load_fixture(a, dir, "weight1"), sb = test::load_fixture(b, dir, "target");
  const auto ia = test::render_rgb(sa, 32, 4), ib = test::render_rgb(sb, 32, 4);
  EXPECT_LT(test::image_diff(ia, ib).max, 1e-5);
  Scene plain = test::load_fixture(morphed_quad(json::array({0.0, 0.0}), nullptr), dir, "weight0");
  EXPECT_GT(test::image_diff(ia, test::render_rgb(plain, 32, 4)).mean, 1e-3);  // the target shows
}

}  // namespace
}  // namespace lancer
