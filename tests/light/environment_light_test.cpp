// Environment lights against closed forms: a white furnace (a diffuse sphere of albedo a in a
// constant environment L is a L everywhere), a floor under an environment that is L above the
// horizon and 0 below (a L), a wall facing the horizon (a L / 2); and the lookup convention of
// Mitsuba 3's envmap checked texel by texel.
#include "lancer/io/environment_loader.h"
#include "lancer/light/environment_light.h"
#include "lancer/render/renderer.h"
#include "lancer/scene/scene.h"
#include "support/chi2.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace lancer {
namespace {

/// An environment that is L above the horizon and 0 below, with `rows` texel rows (rows at
/// v = j / (rows - 1): the one at the horizon is bright, the transition band below it is
/// 180 / (rows - 1) degrees wide).
Environment horizon_environment(float L, int rows = 1025) {
  Environment env;
  env.enabled = true;
  env.width = 4;
  env.height = rows;
  env.texels.assign(size_t(env.width) * size_t(rows), Rgb(0.0f));
  for (int y = 0; y <= rows / 2; ++y)
    for (int x = 0; x < env.width; ++x) env.texels[size_t(y) * size_t(env.width) + size_t(x)] = Rgb(L);
  return env;
}

Scene diffuse_scene(float albedo) {
  Scene s;
  Material m;
  m.albedo = Rgb(albedo);
  s.materials.push_back(m);
  s.render.width = s.render.height = 4;
  s.render.spp = 16;
  s.render.light_samples = 64;
  return s;
}

double mean_g(const Film& f, int x0 = 0, int y0 = 0, int x1 = -1, int y1 = -1) {
  if (x1 < 0) x1 = f.width(), y1 = f.height();
  double sum = 0.0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) sum += f.pixel(x, y).g;
  return sum / double((x1 - x0) * (y1 - y0));
}

TEST(EnvironmentLight, WhiteFurnaceDiffuseSphereIsAlbedoTimesRadiance) {
  for (const bool image : {false, true}) {
    Scene s = diffuse_scene(0.5f);
    s.spheres.push_back({DVec3(0.0), 1.0});
    Shape sh;
    sh.kind = GeometryKind::Sphere;
    s.shapes.push_back(sh);
    // a constant, or an image of the same constant (its own sampling distribution)
    if (image) {
      s.environment = horizon_environment(2.0f, 9);
      for (Rgb& t : s.environment.texels) t = Rgb(2.0f);
    } else {
      s.environment = constant_environment(Rgb(2.0f));
    }
    s.camera.position = DVec3(0, 0, 3);
    s.camera.look_at = DVec3(0.0);
    s.camera.fov_y_degrees = 25.0f;  // the sphere fills the image
    s.render.width = s.render.height = 16;
    s.commit();
    const Film f = render_image(s, render_options_for(s.render)).film;
    // every pixel sees the sphere: a L = 1
    EXPECT_NEAR(mean_g(f), 1.0, 5e-3) << image;
    for (int y = 4; y < 12; ++y)
      for (int x = 4; x < 12; ++x) EXPECT_NEAR(f.pixel(x, y).g, 1.0f, 0.06f) << x << ", " << y << " " << image;
  }
}

TEST(EnvironmentLight, FloorUnderTheSkyIsAlbedoTimesRadianceAndAWallFacingTheHorizonHalfOfIt) {
  for (int wall = 0; wall < 2; ++wall) {
    Scene s = diffuse_scene(0.6f);
    s.environment = horizon_environment(1.5f);
    // a big quad through the origin: the floor (normal +y) or a wall (normal +z)
    const Vec3 a = wall ? Vec3(-50, -50, 0) : Vec3(-50, 0, 50), b = wall ? Vec3(50, -50, 0) : Vec3(50, 0, 50);
    const Vec3 c = wall ? Vec3(50, 50, 0) : Vec3(50, 0, -50), d = wall ? Vec3(-50, 50, 0) : Vec3(-50, 0, -50);
    s.meshes.push_back(make_quad_mesh(a, b, c, d));
    s.shapes.push_back(Shape{});
    s.camera.position = wall ? DVec3(0, 0, 1) : DVec3(0, 1, 0);
    s.camera.look_at = DVec3(0.0);
    s.camera.up = wall ? DVec3(0, 1, 0) : DVec3(0, 0, -1);
    s.camera.fov_y_degrees = 0.01f;
    s.commit();
    const Film f = render_image(s, render_options_for(s.render)).film;
    const double expected = wall ? 0.6 * 1.5 / 2.0 : 0.6 * 1.5;
    EXPECT_NEAR(mean_g(f), expected, 5e-3 * expected) << (wall ? "wall" : "floor");
  }
}

TEST(EnvironmentLight, LookupFollowsMitsubasEnvmapConvention) {
  // texel (i, j) of a w x h image sits at u = (i + 1/2) / w, v = j / (h - 1), bilinear between
  // (checked against Mitsuba 3.9's envmap emitter with a 4 x 3 image: R = column, G = row)
  const int w = 4, h = 3;
  std::vector<Rgb> t;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) t.push_back(Rgb(float(i), float(j), 10.0f));
  EnvironmentLight l;
  l.image = make_environment_image(w, h, t);
  auto at = [&](float u, float v) { return environment_radiance(l, environment_direction(Vec2(u, v))); };
  const struct {
    float u, v;
    Rgb mitsuba;
  } cases[] = {{0.25f, 0.5f, Rgb(0.5f, 1.0f, 10.0f)}, {0.375f, 0.5f, Rgb(1.0f, 1.0f, 10.0f)}, {0.625f, 0.25f, Rgb(2.0f, 0.5f, 10.0f)},
               {0.9f, 0.5f, Rgb(2.7f, 1.0f, 10.0f)},  {0.0f, 0.5f, Rgb(1.5f, 1.0f, 10.0f)},   {0.5f, 1.0f, Rgb(1.5f, 2.0f, 10.0f)}};
  for (const auto& c : cases) {
    const Rgb got = at(c.u, c.v);
    EXPECT_NEAR(got.r, c.mitsuba.r, 1e-4f) << c.u << ", " << c.v;
    EXPECT_NEAR(got.g, c.mitsuba.g, 1e-4f) << c.u << ", " << c.v;
  }
  // the image centre looks towards +z, the zenith is row 0
  EXPECT_NEAR(environment_uv(Vec3(0, 0, 1)).x, 0.5f, 1e-6f);
  EXPECT_NEAR(environment_uv(Vec3(0, 1, 0)).y, 0.0f, 1e-6f);
  // a rotation about +y by 90 degrees moves what was towards +z to +x
  l.cos_rotation = 0.0f;
  l.sin_rotation = 1.0f;
  const Rgb front = environment_radiance(EnvironmentLight{Rgb(1.0f), l.image}, Vec3(0, 0, 1));
  EXPECT_NEAR(glm::length(environment_radiance(l, Vec3(1, 0, 0)) - front), 0.0f, 1e-4f);
}

/// A sky gradient with a small bright sun (the image the Mitsuba cross-check uses too).
std::shared_ptr<const EnvironmentImage> sky_with_sun(int w, int h, const Vec3& sun, float sun_radius) {
  std::vector<Rgb> t;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Vec3 d = environment_direction(Vec2((float(x) + 0.5f) / float(w), float(y) / float(h - 1)));
      Rgb c = d.y > 0.0f ? glm::mix(Rgb(0.9f, 0.95f, 1.0f), Rgb(0.2f, 0.4f, 0.9f), d.y) : Rgb(0.25f, 0.2f, 0.15f);
      if (glm::dot(d, sun) > std::cos(sun_radius)) c = Rgb(400.0f, 350.0f, 300.0f);
      t.push_back(c);
    }
  }
  return make_environment_image(w, h, std::move(t));
}

TEST(EnvironmentLight, SampledDirectionsFollowThePdfAndWeightsAreRadianceOverPdf) {
  // chi-square of sample() against pdf_direction() for an image with a sun, unrotated and rotated
  const Vec3 sun = glm::normalize(Vec3(0.4f, 0.6f, -0.5f));
  for (const float degrees : {0.0f, 70.0f}) {
    EnvironmentLight l;
    l.image = sky_with_sun(64, 33, sun, 0.08f);
    l.cos_rotation = std::cos(glm::radians(degrees));
    l.sin_rotation = std::sin(glm::radians(degrees));
    auto sampler = [&](const Vec2& u, float) -> std::optional<test::DirectionSample> {
      const LightSample s = sample(l, u);
      if (!s) return std::nullopt;
      EXPECT_TRUE(s.infinite && !s.delta);
      return test::DirectionSample(s.wi, s.pdf, s.radiance.g / s.pdf);
    };
    auto density = [&](const DVec3& w) { return double(pdf_direction(l, Vec3(w))); };
    test::Chi2Options o;
    o.name = "environment-" + std::to_string(int(degrees));
    o.samples = 300000;
    o.seed = test::chi2_seed(o.name);
    o.value = [&](const DVec3& w) { return double(environment_radiance(l, Vec3(w)).g); };
    o.weight_tolerance = 2e-3;
    // the density is piecewise constant on the image's cells, whose edges cross the grid's: the
    // cubature of its jumps (the sun's cells are 1e4 times the sky's) is good to a few 1e-3
    o.integral_tolerance = 5e-3;
    const test::Chi2Result r = test::chi2_direction_test(test::SphericalGrid::uniform(20, 40, DVec3(0, 1, 0)), sampler, density, o);
    std::printf("%s\n", r.summary.c_str());
    EXPECT_TRUE(r.passed()) << r.report;
  }
  // a constant environment samples the sphere uniformly
  const EnvironmentLight flat{Rgb(2.0f)};
  EXPECT_NEAR(pdf_direction(flat, Vec3(0, 0, 1)), 1.0 / (4.0 * M_PI), 1e-7);
}

TEST(EnvironmentLight, PowerIsPiRSquaredTimesTheIntegratedRadiance) {
  // a constant L: pi r^2 4 pi L; an image of the same constant gives the same figure
  EnvironmentLight c{Rgb(2.0f)};
  c.scene_radius = 3.0f;
  EXPECT_NEAR(power(c), M_PI * 9.0 * 4.0 * M_PI * 2.0, 1e-3);
  EnvironmentLight i = c;
  i.radiance = Rgb(1.0f);
  i.image = make_environment_image(8, 9, std::vector<Rgb>(72, Rgb(2.0f)));
  EXPECT_NEAR(power(i) / power(c), 1.0, 1e-3);
}

}  // namespace
}  // namespace lancer
