// Skins: linear-blend skinning with JOINTS_0/WEIGHTS_0, inverse bind matrices and a joint
// hierarchy, at the frame time (animated joints), the bind pose without animation, vertex
// motion steps over the shutter. Expected positions are worked out by hand below; the image
// test renders the skinned strip and the same strip pre-deformed in the file.
#include "lancer/render/renderer.h"
#include "support/gltf_render.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lancer {
namespace {

using nlohmann::json;
using test::GltfFixture;

// a strip x in [0, 1], y in {0, 1, 2}: vertices (0,0) (1,0) (0,1) (1,1) (0,2) (1,2)
const std::vector<float> strip = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0, 1, 2, 0};
const std::vector<int> strip_indices = {0, 1, 3, 0, 3, 2, 2, 3, 5, 2, 5, 4};

/// Where joint 1 (bound at y = 1, under joint 0) turned by `angle` about z puts (x, y):
/// T(0, 1) R(angle) T(0, -1) p, the joint's world matrix times its inverse bind matrix.
Vec3 turned(float x, float y, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), yy = y - 1.0;
  return Vec3(float(c * x - s * yy), float(s * x + c * yy + 1.0), 0.0f);
}

/// The strip's vertices with row 0 on joint 0, row 2 on joint 1 and row 1 half on each.
std::vector<Vec3> hand_skinned(double angle) {
  std::vector<Vec3> out;
  for (size_t i = 0; i < 6; ++i) {
    const float x = strip[3 * i], y = strip[3 * i + 1];
    const Vec3 rest(x, y, 0.0f), bent = turned(x, y, angle);
    out.push_back(y == 0.0f ? rest : y == 2.0f ? bent : 0.5f * (rest + bent));
  }
  return out;
}

json quat_z(double angle) { return {0.0, 0.0, std::sin(angle / 2), std::cos(angle / 2)}; }

/// nodes: 0 the skinned mesh (its own transform must be ignored), 1 joint 0, 2 joint 1.
/// With `animate`, joint 1 turns from 0 at t = 0 to `angle` at t = 1; otherwise it rests at `angle`.
GltfFixture skinned_strip(double angle, bool animate, int material = -1) {
  GltfFixture f;
  const int pos = f.floats(strip, "VEC3");
  const int nrm = f.floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int tan = f.floats({1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}, "VEC4");
  const int joints = f.integers({0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, 5121, "VEC4", false);
  const int weights = f.floats({1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 0.5f, 0.5f, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  const int idx = f.integers(strip_indices, 5123, "SCALAR", false, false);
  json prim = {{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"TANGENT", tan}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}}, {"indices", idx}};
  if (material >= 0) prim["material"] = material;
  f.j["meshes"].push_back({{"primitives", {prim}}});
  // inverse bind matrices: joint 0 binds at the origin, joint 1 at (0, 1, 0)
  const int ibm = f.floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1}, "MAT4");
  f.j["skins"].push_back({{"joints", {1, 2}}, {"inverseBindMatrices", ibm}});
  f.root({{"mesh", 0}, {"skin", 0}, {"translation", {5, 5, 5}}});
  f.root({{"children", {2}}});
  f.j["nodes"].push_back({{"translation", {0, 1, 0}}, {"rotation", animate ? quat_z(0.0) : quat_z(angle)}});
  if (animate) {
    const int in = f.floats({0.0f, 1.0f}, "SCALAR");
    const json q0 = quat_z(0.0), q1 = quat_z(angle);
    std::vector<float> keys;
    for (const json& q : {q0, q1})
      for (int i = 0; i < 4; ++i) keys.push_back(q[size_t(i)].get<float>());
    const int out = f.floats(keys, "VEC4");
    json animation;
    animation["samplers"] = json::array({{{"input", in}, {"output", out}}});
    animation["channels"] = json::array({{{"sampler", 0}, {"target", {{"node", 2}, {"path", "rotation"}}}}});
    f.j["animations"] = json::array({animation});
  }
  return f;
}

void expect_positions(const std::vector<Vec3>& got, const std::vector<Vec3>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_NEAR(got[i].x, want[i].x, 1e-5);
    EXPECT_NEAR(got[i].y, want[i].y, 1e-5);
    EXPECT_NEAR(got[i].z, want[i].z, 1e-5);
  }
}

TEST(GltfSkin, BlendsJointMatricesAndIgnoresTheMeshNodeTransform) {
  const std::string dir = test::temp_dir("gltf-skin");
  const double angle = M_PI / 2;
  GltfFixture f = skinned_strip(angle, false, 0);
  f.texture("n.exr");
  f.j["materials"].push_back({{"normalTexture", {{"index", 0}}}});  // so TANGENT is read
  test::write_texture(dir + "/n.exr", 1, 1, [](int, int) { return Vec4(0.5f, 0.5f, 1.0f, 1.0f); });
  const Scene s = test::load_fixture(f, dir, "static");
  ASSERT_EQ(s.shapes.size(), 1u);
  EXPECT_EQ(s.shapes[0].world_from_object, DMat4(1.0));  // placed by its joints only
  const TriangleMesh& m = s.meshes[0];
  expect_positions(m.positions, hand_skinned(angle));
  EXPECT_TRUE(m.motion_positions.empty());
  for (const Vec3& n : m.normals) EXPECT_NEAR(n.z, 1.0f, 1e-6);  // a turn about z keeps +z normals
  EXPECT_NEAR(m.tangents[5].y, 1.0f, 1e-6);                      // joint 1 turns +x into +y
  EXPECT_NEAR(m.tangents[0].x, 1.0f, 1e-6);
  // the bind pose: joints at rest give the mesh as modelled
  const Scene rest = test::load_fixture(skinned_strip(0.0, false), dir, "rest");
  expect_positions(rest.meshes[0].positions, hand_skinned(0.0));
}

TEST(GltfSkin, AnimatedJointsAtTheFrameTimeAndOverTheShutter) {
  const std::string dir = test::temp_dir("gltf-skin-anim");
  const double angle = M_PI / 2;
  GltfOptions at_half;
  at_half.shutter_open = at_half.shutter_close = 0.5;
  const Scene s = test::load_fixture(skinned_strip(angle, true), dir, "half", at_half);
  expect_positions(s.meshes[0].positions, hand_skinned(angle / 2));  // slerp halfway: a 45 degree turn
  GltfOptions blur;
  blur.shutter_open = 0.0;
  blur.shutter_close = 1.0;
  const Scene b = test::load_fixture(skinned_strip(angle, true), dir, "blur", blur);
  const TriangleMesh& m = b.meshes[0];
  ASSERT_EQ(m.motion_positions.size(), 9u);
  expect_positions(m.positions, hand_skinned(0.0));
  expect_positions(m.motion_positions[0], hand_skinned(0.0));
  expect_positions(m.motion_positions[4], hand_skinned(angle / 2));
  expect_positions(m.motion_positions[8], hand_skinned(angle));
  // and it renders with the motion (no error, no NaN)
  Scene r = test::load_fixture(skinned_strip(angle, true), dir, "blur-render", blur);
  r.render.width = r.render.height = 16;
  r.render.spp = 4;
  r.commit();
  EXPECT_TRUE(r.has_motion());
  EXPECT_EQ(render_image(r, render_options_for(r.render)).counts.nonfinite_samples, 0u);
}

// Equivalence: the skinned strip renders as the strip pre-deformed by hand in the file.
TEST(GltfSkin, SkinnedMeshRendersAsTheMeshDeformedByHand) {
  const std::string dir = test::temp_dir("gltf-skin-image");
  const double angle = M_PI / 3;
  const json material = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.7, 0.6, 0.5, 1}}, {"metallicFactor", 0.0}}}, {"doubleSided", true}};
  GltfFixture a = skinned_strip(angle, false, 0);
  a.j["materials"].push_back(material);
  test::view_quad_from_front(a);
  GltfFixture b;
  b.j["materials"].push_back(material);
  std::vector<float> deformed;
  for (const Vec3& p : hand_skinned(angle)) deformed.insert(deformed.end(), {p.x, p.y, p.z});
  json prim;
  prim["attributes"]["POSITION"] = b.floats(deformed, "VEC3");
  prim["attributes"]["NORMAL"] = b.floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  prim["indices"] = b.integers(strip_indices, 5123, "SCALAR", false, false);
  prim["material"] = 0;
  b.j["meshes"].push_back({{"primitives", json::array({prim})}});
  b.root({{"mesh", 0}});
  test::view_quad_from_front(b);
  Scene sa = test::load_fixture(a, dir, "skinned"), sb = test::load_fixture(b, dir, "by-hand");
  const auto ia = test::render_rgb(sa, 32, 4), ib = test::render_rgb(sb, 32, 4);
  EXPECT_LT(test::image_diff(ia, ib).max, 1e-4);
  EXPECT_GT(test::value_range(ia), 0.05);
}

// Degenerate skins load and render without NaN: zero weights, a joint index past the joint
// list, no inverse bind matrices, a joint scaled to zero, weights that do not sum to 1.
TEST(GltfSkin, DegenerateSkinsRenderWithoutNaN) {
  const std::string dir = test::temp_dir("gltf-skin-bad");
  GltfFixture f = skinned_strip(M_PI / 2, true);
  f.j["skins"][0].erase("inverseBindMatrices");
  const int joints = f.integers({0, 0, 0, 0, 7, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, 5123, "VEC4", false);
  const int weights = f.integers({0, 0, 0, 0, 255, 0, 0, 0, 100, 100, 0, 0, 30, 10, 0, 0, 255, 0, 0, 0, 128, 0, 0, 0}, 5121, "VEC4", true);
  f.j["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] = joints;
  f.j["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = weights;
  f.j["nodes"][2]["scale"] = {0, 0, 0};
  test::view_quad_from_front(f);
  GltfOptions blur;
  blur.shutter_close = 1.0;
  Scene s = test::load_fixture(f, dir, "bad", blur);
  for (const Vec3& p : s.meshes[0].positions) EXPECT_TRUE(std::isfinite(p.x + p.y + p.z));
  EXPECT_EQ(s.meshes[0].positions[0], Vec3(5, 5, 5));  // no weight: placed by its node (translation 5, 5, 5)
  s.render.width = s.render.height = 16;
  s.render.spp = 4;
  s.commit();
  EXPECT_EQ(render_image(s, render_options_for(s.render)).counts.nonfinite_samples, 0u);
}

}  // namespace
}  // namespace lancer
