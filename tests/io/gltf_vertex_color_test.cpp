// COLOR_0: float, normalised unsigned byte and unsigned short, VEC3 and VEC4, multiplied into
// the base colour, its alpha into coverage. Image tests: a vertex colour c with base colour 1
// renders as base colour factor c (an equivalent description), and a closed form for Lambert.
#include "support/gltf_render.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lancer {
namespace {

using nlohmann::json;
using test::GltfFixture;

const float c_rgba[4] = {0.8f, 0.35f, 0.1f, 0.4f};

/// COLOR_0 = c on every vertex, encoded as `component_type` (5126 float, 5121 u8, 5123 u16).
int color_accessor(GltfFixture& f, int component_type, bool rgba) {
  const int n = rgba ? 4 : 3;
  if (component_type == 5126) {
    std::vector<float> v;
    for (int i = 0; i < 4; ++i) v.insert(v.end(), c_rgba, c_rgba + n);
    return f.floats(v, rgba ? "VEC4" : "VEC3");
  }
  const double max = component_type == 5121 ? 255.0 : 65535.0;
  std::vector<int> v;
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < n; ++k) v.push_back(int(std::lround(c_rgba[k] * max)));
  return f.integers(v, component_type, rgba ? "VEC4" : "VEC3", true);
}

/// The quantised value of c that an encoding carries (what the reference factor must be).
float encoded(float c, int component_type) {
  if (component_type == 5126) return c;
  const double max = component_type == 5121 ? 255.0 : 65535.0;
  return float(std::lround(c * max) / max);
}

Scene quad_scene(const std::string& dir, const std::string& name, json material, json attributes = json::object()) {
  GltfFixture f;
  material["extensions"]["KHR_materials_specular"] = {{"specularFactor", 0.0}};
  material["pbrMetallicRoughness"]["metallicFactor"] = 0.0;
  material["doubleSided"] = true;
  f.j["materials"].push_back(material);
  f.root({{"mesh", f.quad_mesh(attributes, 0)}});
  test::view_quad_from_front(f, 2.0);
  return test::load_fixture(f, dir, name);
}

TEST(GltfVertexColor, LoaderDecodesEveryEncoding) {
  const std::string dir = test::temp_dir("gltf-color-loader");
  for (int type : {5126, 5121, 5123}) {
    for (bool rgba : {false, true}) {
      SCOPED_TRACE(testing::Message() << "componentType " << type << (rgba ? " VEC4" : " VEC3"));
      GltfFixture f;
      f.root({{"mesh", f.quad_mesh({{"COLOR_0", color_accessor(f, type, rgba)}}, -1)}});
      const Scene s = test::load_fixture(f, dir, "c");
      ASSERT_EQ(s.meshes[0].colors.size(), 4u);
      const Vec4 c = s.meshes[0].colors[2];
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], c_rgba[k], 1.0 / 510.0);
      EXPECT_FLOAT_EQ(c.a, rgba ? encoded(c_rgba[3], type) : 1.0f);
    }
  }
}

// Equivalence: vertex colour c x base colour 1 == base colour factor c; and the closed form
// L = c E cos(theta) / pi for this Lambert quad (E = 2 W/m^2, light 45 degrees off the normal).
TEST(GltfVertexColor, VertexColourTimesWhiteRendersAsTheBaseColourFactor) {
  const std::string dir = test::temp_dir("gltf-color-image");
  for (int type : {5126, 5121, 5123}) {
    for (bool rgba : {false, true}) {
      SCOPED_TRACE(testing::Message() << "componentType " << type << (rgba ? " VEC4" : " VEC3"));
      GltfFixture f;
      f.j["materials"].push_back({{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 1}}, {"metallicFactor", 0.0}}},
                                  {"doubleSided", true}, {"extensions", {{"KHR_materials_specular", {{"specularFactor", 0.0}}}}}});
      f.root({{"mesh", f.quad_mesh({{"COLOR_0", color_accessor(f, type, rgba)}}, 0)}});
      test::view_quad_from_front(f, 2.0);
      Scene a = test::load_fixture(f, dir, "vertex");
      const float r = encoded(c_rgba[0], type), g = encoded(c_rgba[1], type), b = encoded(c_rgba[2], type);
      Scene ref = quad_scene(dir, "factor", {{"pbrMetallicRoughness", {{"baseColorFactor", {r, g, b, 1}}}}});
      const auto ia = test::render_rgb(a, 16, 1), ib = test::render_rgb(ref, 16, 1);
      EXPECT_LT(test::image_diff(ia, ib).max, 1e-6);
      const Vec3 centre = test::pixel(ia, 16, 8, 8);
      const float lambert = 2.0f * std::cos(float(M_PI) / 4.0f) / float(M_PI);
      EXPECT_NEAR(centre.x, r * lambert, 1e-4f);
      EXPECT_NEAR(centre.y, g * lambert, 1e-4f);
      EXPECT_NEAR(centre.z, b * lambert, 1e-4f);
    }
  }
}

// Equivalence: vertex alpha multiplies coverage: BLEND with vertex alpha a == BLEND with factor
// alpha a (the same stochastic choices), and MASK below the cutoff shows what is behind.
TEST(GltfVertexColor, VertexAlphaIsCoverage) {
  const std::string dir = test::temp_dir("gltf-color-alpha");
  for (int type : {5126, 5121, 5123}) {
    SCOPED_TRACE(type);
    const float alpha = encoded(c_rgba[3], type);
    GltfFixture g;
    g.j["materials"].push_back({{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 1}}, {"metallicFactor", 0.0}}},
                                {"alphaMode", "BLEND"}, {"doubleSided", true},
                                {"extensions", {{"KHR_materials_specular", {{"specularFactor", 0.0}}}}}});
    const int col = color_accessor(g, type, true);
    g.root({{"mesh", g.quad_mesh({{"COLOR_0", col}}, 0)}});
    test::view_quad_from_front(g, 2.0);
    Scene a = test::load_fixture(g, dir, "blend-vertex");
    const float r = encoded(c_rgba[0], type), gg = encoded(c_rgba[1], type), b = encoded(c_rgba[2], type);
    Scene ref = quad_scene(dir, "blend-factor", {{"pbrMetallicRoughness", {{"baseColorFactor", {r, gg, b, alpha}}}}, {"alphaMode", "BLEND"}});
    const auto ia = test::render_rgb(a, 16, 16), ib = test::render_rgb(ref, 16, 16);
    EXPECT_LT(test::image_diff(ia, ib).max, 1e-6);
    // about a fraction alpha of the samples hit the quad (nothing behind it: black)
    const float lambert = 2.0f * std::cos(float(M_PI) / 4.0f) / float(M_PI);
    double mean = 0.0;
    for (size_t i = 0; i < ia.size(); i += 3) mean += ia[i];
    EXPECT_NEAR(mean / double(ia.size() / 3), alpha * r * lambert, 0.1 * r * lambert);
  }
  // MASK: vertex alpha 0.4 < cutoff 0.5: the quad is cut away entirely
  GltfFixture m;
  m.j["materials"].push_back({{"pbrMetallicRoughness", {{"metallicFactor", 0.0}}}, {"alphaMode", "MASK"}, {"doubleSided", true}});
  m.root({{"mesh", m.quad_mesh({{"COLOR_0", color_accessor(m, 5126, true)}}, 0)}});
  test::view_quad_from_front(m, 2.0);
  Scene masked = test::load_fixture(m, dir, "mask");
  EXPECT_EQ(masked.materials[0].alpha_mode, AlphaMode::Mask);  // kept: the vertex alpha needs the test
  EXPECT_EQ(test::value_range(test::render_rgb(masked, 8, 1)), 0.0);
}

}  // namespace
}  // namespace lancer
