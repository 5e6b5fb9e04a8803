// Whitted transport against closed-form answers: a point light over a diffuse plane, a blocker,
// mirrors, and deep recursion between two facing mirrors.
#include "lancer/render/renderer.h"
#include "lancer/render/whitted_integrator.h"
#include "support/irradiance.h"
#include "support/test_scenes.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace lancer {
namespace {

// L = albedo / pi * I cos(theta) / r^2 at the hit point of a ray
double expected_radiance(double albedo, double intensity, const DVec3& p, const DVec3& light) {
  const DVec3 d = light - p;
  const double r2 = glm::dot(d, d);
  const double cos_theta = d.y / std::sqrt(r2);
  return albedo / M_PI * intensity * cos_theta / r2;
}

TEST(WhittedIntegrator, PointLightOverDiffusePlaneMatchesClosedForm) {
  const DVec3 light(0.3, 2.0, -0.4), eye(0.0, 5.0, 0.0);
  Scene scene = test::plane_with_point_light(0.5f, 7.0f, light, eye);
  scene.commit();
  const WhittedIntegrator integrator(scene, {});
  RayCounts counts;
  std::vector<PendingRay> stack;
  Sampler sampler(SamplerKind::Independent, 1, 0);
  int checked = 0;
  for (double x = -3.0; x <= 3.0; x += 0.5) {
    for (double z = -3.0; z <= 3.0; z += 0.75) {
      const DVec3 target(x, 0.0, z);
      Ray ray;  // render space: the camera sits at the origin
      ray.o = Vec3(0.0f);
      ray.d = Vec3(glm::normalize(target - eye));
      const Rgb l = integrator.li(ray, sampler, counts, stack);
      SurfaceInteraction si;
      ASSERT_TRUE(scene.intersect(ray, si));
      const DVec3 p = DVec3(si.p) + scene.render_origin();
      const double expected = expected_radiance(0.5, 7.0, p, light);
      EXPECT_NEAR(l.r, expected, 1e-4 * expected) << x << ", " << z;
      EXPECT_EQ(l.r, l.g);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_EQ(counts.shadow, uint64_t(checked));
}

TEST(WhittedIntegrator, PixelRadianceOfRenderedImageMatchesClosedForm) {
  const DVec3 light(0.5, 1.5, 0.2), eye(0.0, 3.0, 0.0);
  Scene scene = test::plane_with_point_light(0.8f, 2.0f, light, eye);
  scene.camera.fov_y_degrees = 0.001f;  // a pixel's footprint is ~1e-7 units: the radiance is constant over it
  scene.render.width = scene.render.height = 4;
  scene.render.spp = 4;
  scene.commit();
  const RenderOutput out = render_image(scene, {});
  const double expected = expected_radiance(0.8, 2.0, DVec3(0.0), light);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_NEAR(out.film.pixel(x, y).g, expected, 1e-4 * expected);
}

TEST(WhittedIntegrator, BlockerCastsAFullShadow) {
  const DVec3 light(0.0, 2.0, 0.0), eye(0.0, 5.0, 0.0);
  Scene scene = test::plane_with_point_light(0.5f, 7.0f, light, eye);
  scene.spheres.push_back({DVec3(0.0, 1.0, 0.0), 0.2});
  Shape blocker;
  blocker.kind = GeometryKind::Sphere;
  blocker.geometry = 0;
  blocker.material = 0;
  scene.shapes.push_back(blocker);
  scene.commit();
  const WhittedIntegrator integrator(scene, {});
  RayCounts counts;
  std::vector<PendingRay> stack;
  Sampler sampler(SamplerKind::Independent, 1, 0);
  auto radiance_at = [&](const DVec3& target) {
    Ray ray;
    ray.d = Vec3(glm::normalize(target - eye));
    return integrator.li(ray, sampler, counts, stack).r;
  };
  // under the sphere's shadow (the ray from the eye passes by the sphere's side)
  EXPECT_EQ(radiance_at(DVec3(0.5, 0.0, 0.05)) > 0.0f, true);  // outside the umbra: lit
  EXPECT_EQ(radiance_at(DVec3(0.05, 0.0, 0.3)), 0.0f);          // the sphere (r 0.2 at h 1) shadows |x| < ~0.4
  EXPECT_EQ(radiance_at(DVec3(0.3, 0.0, -0.2)), 0.0f);
}

TEST(WhittedIntegrator, TwoFacingMirrorsAtDepth1000DoNotOverflow) {
  Scene scene;
  Material mirror;
  mirror.kind = MaterialKind::Mirror;
  mirror.reflectance = Rgb(1.0f);
  scene.materials.push_back(mirror);
  scene.meshes.push_back(make_quad_mesh(Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(1, 1, 0), Vec3(-1, 1, 0)));
  Shape a;
  a.world_from_object = glm::translate(DMat4(1.0), DVec3(0, 0, -1));
  Shape b;
  b.world_from_object = glm::translate(DMat4(1.0), DVec3(0, 0, 1)) * glm::rotate(DMat4(1.0), M_PI, DVec3(0, 1, 0));
  scene.shapes = {a, b};
  scene.render.background = Rgb(1.0f);
  scene.camera.position = DVec3(0, 0, 0);
  scene.camera.look_at = DVec3(0, 0, -1);
  scene.commit();
  IntegratorOptions options;
  options.max_depth = 1000;
  const WhittedIntegrator integrator(scene, options);
  RayCounts counts;
  std::vector<PendingRay> stack;
  Sampler sampler(SamplerKind::Independent, 1, 0);
  Ray ray;
  ray.d = Vec3(0, 0, -1);
  const Rgb l = integrator.li(ray, sampler, counts, stack);
  EXPECT_EQ(counts.reflection, 1000u);  // the path ends at max depth, black (no light)
  EXPECT_EQ(l, Rgb(0.0f));
  EXPECT_TRUE(is_finite(l));
}

}  // namespace
}  // namespace lancer

namespace lancer {
namespace {

TEST(WhittedIntegrator, RectangleLightOverDiffusePlaneMatchesLambertFormula) {
  // plane y = 0 (albedo 0.6), a 1 x 0.5 one-sided light at y = 0.8 facing down; the camera looks
  // straight down at (0.9, 0, 0.1), beside the light, with a tiny field of view
  const DVec3 target(0.9, 0.0, 0.1);
  const Vec3 p0(-0.5f, 0.8f, -0.25f), p1(0.5f, 0.8f, -0.25f), p2(0.5f, 0.8f, 0.25f), p3(-0.5f, 0.8f, 0.25f);
  const std::vector<DVec3> poly = {DVec3(p0), DVec3(p1), DVec3(p2), DVec3(p3)};
  const double expected = 0.6 / M_PI * test::polygon_irradiance_quadrature(poly, DVec3(0, -1, 0), target, DVec3(0, 1, 0), 4.0);
  for (LightSampling strategy : {LightSampling::Area, LightSampling::SolidAngle}) {
    Scene scene = test::plane_with_point_light(0.6f, 0.0f, DVec3(0, 5, 0), DVec3(target.x, 3.0, target.z));
    scene.lights.clear();
    Material emitter;
    emitter.albedo = Rgb(0.0f);
    emitter.emission = Rgb(4.0f);
    emitter.back_face = BackFace::Black;
    scene.materials.push_back(emitter);
    scene.meshes.push_back(make_quad_mesh(p0, p1, p2, p3));
    Shape light;
    light.geometry = 1;
    light.material = 1;
    scene.shapes.push_back(light);
    scene.camera.fov_y_degrees = 0.001f;
    scene.render.width = scene.render.height = 2;
    scene.render.spp = 256;
    scene.render.light_samples = 64;
    scene.render.light_sampling = strategy;
    scene.commit();
    ASSERT_EQ(scene.area_lights().size(), 1u);
    EXPECT_TRUE(std::holds_alternative<RectangleLight>(scene.render_lights()[scene.area_lights()[0]]));
    const RenderOutput out = render_image(scene, render_options_for(scene.render));
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) EXPECT_NEAR(out.film.pixel(x, y).g / expected, 1.0, 0.005) << light_sampling_name(strategy);
  }
}

TEST(WhittedIntegrator, ManyLightsArePickedByPowerWithABoundedShadowRayCount) {
  // 24 small one-sided emitters of different radiance over a diffuse plane
  const DVec3 target(0.0, 0.0, 0.0);
  Scene scene = test::plane_with_point_light(0.5f, 0.0f, DVec3(0, 5, 0), DVec3(0.0, 3.0, 0.0));
  scene.lights.clear();
  double expected = 0.0;
  for (int i = 0; i < 24; ++i) {
    Material m;
    m.albedo = Rgb(0.0f);
    m.emission = Rgb(1.0f + float(i % 5));
    m.back_face = BackFace::Black;
    scene.materials.push_back(m);
    const float x = -1.2f + 0.2f * float(i % 12), z = i < 12 ? -0.6f : 0.6f;
    const Vec3 p0(x, 1.0f, z), p1(x + 0.1f, 1.0f, z), p2(x + 0.1f, 1.0f, z + 0.1f), p3(x, 1.0f, z + 0.1f);
    scene.meshes.push_back(make_quad_mesh(p0, p1, p2, p3));
    Shape s;
    s.geometry = uint32_t(scene.meshes.size() - 1);
    s.material = uint32_t(scene.materials.size() - 1);
    scene.shapes.push_back(s);
    expected += 0.5 / M_PI * test::polygon_irradiance_quadrature({DVec3(p0), DVec3(p1), DVec3(p2), DVec3(p3)}, DVec3(0, -1, 0),
                                                                 target, DVec3(0, 1, 0), 1.0 + double(i % 5), 60);
  }
  scene.camera.fov_y_degrees = 0.001f;
  scene.render.width = scene.render.height = 1;
  scene.render.spp = 1024;
  scene.render.light_samples = 16;
  scene.commit();
  ASSERT_EQ(scene.area_lights().size(), 24u);
  const RenderOutput out = render_image(scene, render_options_for(scene.render));
  EXPECT_EQ(out.counts.shadow, 1024u * 16u);  // 16 per shading point, not 16 per light
  EXPECT_NEAR(out.film.pixel(0, 0).g / expected, 1.0, 0.01);
}

}  // namespace
}  // namespace lancer
