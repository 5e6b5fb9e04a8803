// Glossy transport: a white rough sphere under a uniform background reflects exactly the GGX
// albedo (its known single-scattering loss), and MIS of light and lobe sampling is unbiased
// against lobe sampling alone.
#include "lancer/render/renderer.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace lancer {
namespace {

TEST(Glossy, WhiteRoughSphereInAUniformBackgroundReflectsTheGgxAlbedo) {
  // roughness 1 (alpha 1): the albedo at normal incidence is exactly 1 - ln 2
  Scene s;
  Material m;
  m.kind = MaterialKind::Mirror;
  m.reflectance = Rgb(1.0f);
  m.roughness = 1.0f;
  s.materials.push_back(m);
  s.spheres.push_back({DVec3(0.0), 1.0});
  Shape sh;
  sh.kind = GeometryKind::Sphere;
  s.shapes.push_back(sh);
  s.camera.position = DVec3(0, 0, 100);
  s.camera.look_at = DVec3(0.0);
  s.camera.fov_y_degrees = 0.01f;
  s.render.width = s.render.height = 3;
  s.render.spp = 256;
  s.render.glossy_samples = 16;
  s.render.background = Rgb(1.0f);
  s.commit();
  const RenderOutput out = render_image(s, render_options_for(s.render));
  const double expected = 1.0 - std::log(2.0);
  double mean = 0.0;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) mean += out.film.pixel(x, y).g / 9.0;
  std::printf("white rough sphere (alpha 1), normal incidence: %.4f, GGX albedo 1 - ln 2 = %.4f\n", mean, expected);
  EXPECT_NEAR(mean, expected, 0.01);
}

Scene glossy_plane_under_light() {
  Scene s = test::plane_with_point_light(0.5f, 0.0f, DVec3(0, 5, 0), DVec3(0, 1.2, 2.0));
  s.lights.clear();
  s.materials[0].kind = MaterialKind::Mirror;
  s.materials[0].reflectance = Rgb(0.9f);
  s.materials[0].roughness = 0.35f;
  Material e;
  e.albedo = Rgb(0.0f);
  e.emission = Rgb(5.0f);
  e.back_face = BackFace::Black;
  s.materials.push_back(e);
  // a one-sided light facing down, seen in the plane's reflection
  s.meshes.push_back(make_quad_mesh(Vec3(-0.5f, 1.0f, -1.3f), Vec3(0.5f, 1.0f, -1.3f), Vec3(0.5f, 1.0f, -0.7f), Vec3(-0.5f, 1.0f, -0.7f)));
  Shape light;
  light.geometry = 1;
  light.material = 1;
  s.shapes.push_back(light);
  s.camera.look_at = DVec3(0, 0, -0.5);
  s.camera.up = DVec3(0, 1, 0);
  s.camera.fov_y_degrees = 40.0f;
  s.render.width = s.render.height = 20;
  s.render.max_depth = 1;
  s.render.glossy_samples = 4;
  s.commit();
  return s;
}

TEST(Glossy, MisIsUnbiasedAgainstLobeSamplingOnly) {
  Scene s = glossy_plane_under_light();
  ASSERT_EQ(s.area_lights().size(), 1u);
  RenderOptions mis = render_options_for(s.render);
  s.render.spp = 256;
  mis = render_options_for(s.render);
  const RenderOutput a = render_image(s, mis);
  RenderOptions lobe = mis;
  lobe.integrator.glossy_mis = false;
  s.render.spp = 2048;
  const RenderOutput b = render_image(s, lobe);
  double sum_a = 0, sum_b = 0, sq = 0, ref2 = 0;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) {
      const double va = a.film.pixel(x, y).g, vb = b.film.pixel(x, y).g;
      sum_a += va, sum_b += vb, sq += (va - vb) * (va - vb), ref2 += vb * vb;
    }
  std::printf("glossy plane under an area light: mean with MIS %.5f, lobe sampling only %.5f, relative RMS diff %.4f\n",
              sum_a / 400, sum_b / 400, std::sqrt(sq / ref2));
  ASSERT_GT(sum_b, 1.0);
  EXPECT_NEAR(sum_a / sum_b, 1.0, 0.01);
  EXPECT_LT(std::sqrt(sq / ref2), 0.05);
}

}  // namespace
}  // namespace lancer
