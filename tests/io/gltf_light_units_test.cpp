// Light units: KHR_lights_punctual's candela (point, spot) and lux (directional) are divided by
// 683 lm/W, the factor Blender's glTF exporter multiplies its Watts by (with 1/(4 pi) for point
// and spot lamps); emission is radiance as written. Checked against closed forms of a Lambert
// quad: L = a/pi x I cos(theta)/d^2, L = a/pi x E cos(theta), L = emissive x strength.
#include "support/gltf_render.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lancer {
namespace {

using nlohmann::json;
using test::GltfFixture;

/// What Blender's exporter (SPEC lighting mode, the default) writes for a point or spot lamp of
/// `watts`: W / (4 pi) x 683 candela; a sun of strength S W/m^2: S x 683 lux.
double blender_candela(double watts) { return watts / (4.0 * M_PI) * 683.0; }

GltfFixture lambert_quad(double albedo) {
  GltfFixture f;
  f.j["materials"].push_back({{"pbrMetallicRoughness", {{"baseColorFactor", {albedo, albedo, albedo, 1}}, {"metallicFactor", 0.0}}},
                              {"extensions", {{"KHR_materials_specular", {{"specularFactor", 0.0}}}}}});
  f.root({{"mesh", f.quad_mesh({}, 0)}});
  f.j["cameras"].push_back({{"type", "perspective"}, {"perspective", {{"yfov", 0.6}, {"znear", 0.1}}}});
  f.root({{"camera", 0}, {"translation", {0, 0, 3}}});
  return f;
}

void add_light(GltfFixture& f, json light, json node = json::object()) {
  f.j["extensions"]["KHR_lights_punctual"]["lights"].push_back(light);
  node["extensions"]["KHR_lights_punctual"]["light"] = int(f.j["extensions"]["KHR_lights_punctual"]["lights"].size()) - 1;
  f.root(node);
}

TEST(GltfLightUnits, BlenderLampsComeOutInWattsPerSteradian) {
  const std::string dir = test::temp_dir("gltf-units");
  GltfFixture f = lambert_quad(0.5);
  add_light(f, {{"type", "point"}, {"intensity", blender_candela(1000.0)}});
  add_light(f, {{"type", "spot"}, {"intensity", blender_candela(1000.0)}, {"spot", {{"outerConeAngle", 0.5}}}});
  add_light(f, {{"type", "directional"}, {"intensity", 3.0 * 683.0}});
  const Scene s = test::load_fixture(f, dir, "units");
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_NEAR(s.lights[0].intensity.r, 1000.0 / (4.0 * M_PI), 1e-3);  // Cycles' point lamp: P / (4 pi) W/sr
  EXPECT_NEAR(s.lights[1].intensity.r, 1000.0 / (4.0 * M_PI), 1e-3);  // spots are specified as points
  EXPECT_NEAR(s.lights[2].intensity.r, 3.0, 1e-6);                     // a sun of strength 3: 3 W/m^2
  GltfOptions watts;
  watts.lumens_per_watt = 1.0;  // files that already hold W/sr (Blender's "Unitless" mode)
  EXPECT_NEAR(test::load_fixture(f, dir, "raw", watts).lights[2].intensity.r, 3.0 * 683.0, 1e-3);
}

// Closed form: a 100 W Blender point lamp 2 above a Lambert quad of albedo 0.5 gives, at the foot
// of the light, L = 0.5 / pi x (100 / 4 pi) / 2^2; a 3 W/m^2 sun at 45 degrees L = 0.5 / pi x 3 cos 45.
TEST(GltfLightUnits, RenderedRadianceMatchesTheClosedForm) {
  const std::string dir = test::temp_dir("gltf-units-image");
  GltfFixture p = lambert_quad(0.5);
  add_light(p, {{"type", "point"}, {"intensity", blender_candela(100.0)}}, {{"translation", {0, 0, 2}}});
  Scene sp = test::load_fixture(p, dir, "point");
  const auto ip = test::render_rgb(sp, 33, 4);
  EXPECT_NEAR(test::pixel(ip, 33, 16, 16).x, 0.5 / M_PI * (100.0 / (4.0 * M_PI)) / 4.0, 1e-3);
  GltfFixture d = lambert_quad(0.5);
  const double h = std::sin(M_PI / 8.0);
  add_light(d, {{"type", "directional"}, {"intensity", 3.0 * 683.0}}, {{"rotation", {h, 0.0, 0.0, std::cos(M_PI / 8.0)}}});
  Scene sd = test::load_fixture(d, dir, "sun");
  const auto id = test::render_rgb(sd, 33, 1);
  EXPECT_NEAR(test::pixel(id, 33, 16, 16).x, 0.5 / M_PI * 3.0 * std::cos(M_PI / 4.0), 1e-4);
  // emission is radiance as written (Blender exports emission strength unconverted)
  GltfFixture e = lambert_quad(0.0);
  e.j["materials"][0]["emissiveFactor"] = {1.0, 0.5, 0.25};
  e.j["materials"][0]["extensions"]["KHR_materials_emissive_strength"] = {{"emissiveStrength", 4.0}};
  Scene se = test::load_fixture(e, dir, "emission");
  const Vec3 c = test::pixel(test::render_rgb(se, 9, 1), 9, 4, 4);
  EXPECT_NEAR(c.x, 4.0, 1e-5);
  EXPECT_NEAR(c.y, 2.0, 1e-5);
  EXPECT_NEAR(c.z, 1.0, 1e-5);
}

}  // namespace
}  // namespace lancer
