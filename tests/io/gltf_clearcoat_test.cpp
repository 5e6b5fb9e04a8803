// KHR_materials_clearcoat: the loader's fields (factors, the three textures with their uv sets
// and transforms, tangents for a coat-only normal map), and images against closed forms: under a
// constant environment L a coat over a black, non-specular base shows c Fc(wo.nc) L where it is
// smooth (the delta reflection sees L), c Fc(wo.nc) E(wo) L where it is rough (E = the GGX lobe's
// directional albedo, integrated here by quadrature), with nc the coat's normal map and never the
// base's; KHR_materials_sheen's warning. Correctness kind: closed forms from the scene
// description; no golden images.
#include "support/gltf_render.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lancer {
namespace {

using nlohmann::json;
using test::GltfFixture;

const std::vector<float> corner_uvs = {0, 0, 1, 0, 1, 1, 0, 1};

double schlick(double f0, double c) { return f0 + (1.0 - f0) * std::pow(1.0 - c, 5.0); }

/// A constant tangent-space normal map (EXR, linear): n encoded as (n + 1) / 2.
std::string normal_texture(const std::string& dir, const std::string& name, const DVec3& n) {
  const std::string path = dir + "/" + name + ".exr";
  test::write_texture(path, 4, 4, [&](int, int) { return Vec4(Vec3(0.5 * n + 0.5), 1.0f); });
  return name + ".exr";
}

// ---- loader -------------------------------------------------------------------------------

TEST(GltfClearcoat, LoaderReadsFactorsTexturesUvSetsAndTransforms) {
  const std::string dir = test::temp_dir("gltf-clearcoat-loader");
  GltfFixture f;
  const int tex = f.texture(normal_texture(dir, "flat", DVec3(0, 0, 1)));
  json coat = {{"clearcoatFactor", 0.7},
               {"clearcoatTexture", {{"index", tex}, {"texCoord", 1}}},
               {"clearcoatRoughnessFactor", 0.3},
               {"clearcoatRoughnessTexture", {{"index", tex}, {"extensions", {{"KHR_texture_transform", {{"offset", {0.25, 0.5}}}}}}}},
               {"clearcoatNormalTexture", {{"index", tex}, {"scale", 0.5}}}};
  f.j["materials"].push_back({{"extensions", {{"KHR_materials_clearcoat", coat}}}});
  f.j["materials"].push_back({{"extensions", {{"KHR_materials_clearcoat", {{"clearcoatFactor", 0}, {"clearcoatTexture", {{"index", tex}}}}}}}});
  const int uv0 = f.floats(corner_uvs, "VEC2"), uv1 = f.floats({0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f}, "VEC2");
  f.root({{"mesh", f.quad_mesh({{"TEXCOORD_0", uv0}, {"TEXCOORD_1", uv1}}, 0)}});
  f.root({{"mesh", f.quad_mesh({{"TEXCOORD_0", uv0}}, 1)}, {"translation", {3, 0, 0}}});
  f.j["extensionsUsed"] = {"KHR_materials_clearcoat", "KHR_texture_transform"};
  f.j["extensionsRequired"] = {"KHR_materials_clearcoat"};  // supported: no error
  const Scene s = test::load_fixture(f, dir, "coat");
  ASSERT_GE(s.materials.size(), 2u);
  const Material& m = s.materials[s.shapes[0].material];
  EXPECT_FLOAT_EQ(m.clearcoat, 0.7f);
  EXPECT_FLOAT_EQ(m.clearcoat_roughness, 0.3f);
  EXPECT_GE(m.clearcoat_texture, 0);
  EXPECT_GE(m.clearcoat_roughness_texture, 0);
  EXPECT_GE(m.clearcoat_normal_texture, 0);
  EXPECT_FLOAT_EQ(m.clearcoat_normal_scale, 0.5f);
  EXPECT_EQ(m.clearcoat_uv.set, 1);  // TEXCOORD_1
  EXPECT_EQ(m.clearcoat_roughness_uv.set, 0);
  EXPECT_EQ(m.clearcoat_roughness_uv.apply(Vec2(0.5f, 0.5f)), Vec2(0.75f, 1.0f));
  EXPECT_EQ(m.normal_texture, -1);
  // the coat's normal map alone asks for tangents (generated: the file has none)
  const TriangleMesh& mesh = s.meshes[s.shapes[0].geometry];
  ASSERT_EQ(mesh.tangents.size(), 4u);
  EXPECT_NEAR(mesh.tangents[0].x, 1.0f, 1e-5f);  // +u runs along +x on this quad
  // "if clearcoatFactor is zero, the whole clearcoat layer is disabled"
  const Material& off = s.materials[s.shapes[1].material];
  EXPECT_EQ(off.clearcoat, 0.0f);
  EXPECT_EQ(off.clearcoat_texture, -1);
}

// ---- images against closed forms ----------------------------------------------------------

constexpr double env_radiance = 0.8;
constexpr double view_degrees = 60.0;  // between the view direction and the quad's normal

/// The quad (z = 0, facing +z) seen by an orthographic camera 60 degrees off its normal (wo =
/// (0, -sin 60, cos 60)), so that every pixel sees the quad with the same wo; a black base
/// without specular (KHR_materials_specular 0) under the coat; a constant environment L.
std::vector<float> render_coat(const std::string& dir, const std::string& name, json coat, const std::string& coat_normal = "",
                               const std::string& base_normal = "", int spp = 4) {
  GltfFixture f;
  json m = {{"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, 1}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.5}}}};
  if (!coat_normal.empty()) coat["clearcoatNormalTexture"] = {{"index", f.texture(coat_normal)}};
  if (!base_normal.empty()) m["normalTexture"] = {{"index", f.texture(base_normal)}};
  m["extensions"] = {{"KHR_materials_specular", {{"specularFactor", 0.0}}}, {"KHR_materials_clearcoat", coat}};
  f.j["materials"].push_back(m);
  f.root({{"mesh", f.quad_mesh({{"TEXCOORD_0", f.floats(corner_uvs, "VEC2")}}, 0)}});
  const double t = glm::radians(view_degrees);
  f.j["cameras"].push_back({{"type", "orthographic"}, {"orthographic", {{"xmag", 0.3}, {"ymag", 0.3}, {"znear", 0.1}, {"zfar", 100.0}}}});
  f.root({{"camera", 0},
          {"translation", {0.0, -3.0 * std::sin(t), 3.0 * std::cos(t)}},
          {"rotation", {std::sin(t / 2), 0.0, 0.0, std::cos(t / 2)}}});  // -z turned up to (0, sin, -cos)
  f.j["extensionsUsed"] = {"KHR_materials_clearcoat", "KHR_materials_specular"};
  GltfOptions options;
  options.default_lights = false;
  Scene s = test::load_fixture(f, dir, name, options);
  s.environment.enabled = true;
  s.environment.radiance = Rgb(float(env_radiance));
  return test::render_rgb(s, 16, spp);
}

double mean(const std::vector<float>& rgb) {
  double sum = 0.0;
  for (float v : rgb) sum += v;
  return sum / double(rgb.size());
}

const DVec3 wo_view(0.0, -std::sin(glm::radians(view_degrees)), std::cos(glm::radians(view_degrees)));

TEST(GltfClearcoat, SmoothCoatOverABlackBaseReflectsItsFresnelTimesTheEnvironment) {
  const std::string dir = test::temp_dir("gltf-clearcoat-smooth");
  const double c = 0.8;
  const auto img = render_coat(dir, "smooth", {{"clearcoatFactor", c}});
  const double want = c * schlick(0.04, wo_view.z) * env_radiance;
  for (float v : img) ASSERT_NEAR(v, want, 1e-5 * want + 1e-7);
  // without the coat the base reflects nothing
  const auto none = render_coat(dir, "none", {{"clearcoatFactor", 0.0}});
  EXPECT_LT(mean(none), 1e-7);
}

TEST(GltfClearcoat, CoatNormalMapTiltsTheCoatAndTheBaseNormalMapDoesNot) {
  const std::string dir = test::temp_dir("gltf-clearcoat-normal");
  const double c = 1.0, tilt = glm::radians(30.0);
  const DVec3 nc(std::sin(tilt), 0.0, std::cos(tilt));  // tangent space = (x, y, z) on this quad
  const std::string tilted = normal_texture(dir, "tilted", nc);
  const auto img = render_coat(dir, "coat-map", {{"clearcoatFactor", c}}, tilted);
  const double want = c * schlick(0.04, glm::dot(wo_view, nc)) * env_radiance;
  for (float v : img) ASSERT_NEAR(v, want, 1e-4 * want);
  // the base's normal map (the same tilt) leaves the coat on the vertex normal
  const auto base = render_coat(dir, "base-map", {{"clearcoatFactor", c}}, "", tilted);
  const double flat = c * schlick(0.04, wo_view.z) * env_radiance;
  for (float v : base) ASSERT_NEAR(v, flat, 1e-4 * flat);
  EXPECT_GT(std::abs(want - flat), 0.01);  // the two differ well beyond the tolerance
}

/// E(wo) = the integral of D G2 / (4 wo.z) over the hemisphere (GGX, height-correlated Smith),
/// by the midpoint rule in (cos theta, phi).
double ggx_albedo(const DVec3& wo, double a) {
  auto lambda = [a](double c) { return 0.5 * (std::sqrt(1.0 + a * a * (1.0 - c * c) / (c * c)) - 1.0); };
  const int nt = 800, np = 800;
  double sum = 0.0;
  for (int i = 0; i < nt; ++i) {
    const double ci = (i + 0.5) / nt, si = std::sqrt(1.0 - ci * ci);
    for (int j = 0; j < np; ++j) {
      const double phi = 2.0 * M_PI * (j + 0.5) / np;
      const DVec3 wi(si * std::cos(phi), si * std::sin(phi), ci);
      const DVec3 h = glm::normalize(wo + wi);
      const double t = h.z * h.z * (a * a - 1.0) + 1.0, d = a * a / (M_PI * t * t);
      sum += d / (1.0 + lambda(wo.z) + lambda(ci)) / (4.0 * wo.z);
    }
  }
  return sum * (1.0 / nt) * (2.0 * M_PI / np);
}

TEST(GltfClearcoat, RoughCoatReflectsItsFresnelTimesTheGgxAlbedoOfTheEnvironment) {
  const std::string dir = test::temp_dir("gltf-clearcoat-rough");
  const double c = 0.9, roughness = 0.5;
  const auto img = render_coat(dir, "rough", {{"clearcoatFactor", c}, {"clearcoatRoughnessFactor", roughness}}, "", "", 64);
  const double want = c * schlick(0.04, wo_view.z) * ggx_albedo(wo_view, roughness * roughness) * env_radiance;
  // light and lobe samples of a constant environment, combined by MIS: noisy per pixel, unbiased
  EXPECT_NEAR(mean(img), want, 0.01 * want);
}

// KHR_materials_sheen is not rendered (docs/gltf.md): the file loads, the material is its base,
// and one warning says the sheen is left out.
TEST(GltfSheen, IsLeftOutWithAWarningThatSaysSo) {
  const std::string dir = test::temp_dir("gltf-sheen");
  GltfFixture f;
  f.j["materials"].push_back({{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.4, 0.6, 1}}}},
                              {"extensions", {{"KHR_materials_sheen", {{"sheenColorFactor", {1, 1, 1}}, {"sheenRoughnessFactor", 0.5}}}}}});
  f.root({{"mesh", f.quad_mesh({{"TEXCOORD_0", f.floats(corner_uvs, "VEC2")}}, 0)}});
  f.j["extensionsUsed"] = {"KHR_materials_sheen"};
  const std::string path = dir + "/sheen.gltf";
  test::write_file(path, f.text());
  testing::internal::CaptureStderr();
  const Scene s = load_gltf(path);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("KHR_materials_sheen is not rendered"), std::string::npos) << err;
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].albedo, Rgb(0.2f, 0.4f, 0.6f));
  EXPECT_EQ(s.materials[0].clearcoat, 0.0f);
}

}  // namespace
}  // namespace lancer
