// Thin-lens depth of field: the circle of confusion of a point off the focal plane has the
// predicted diameter, a point on the focal plane stays sharp, aperture 0 is the pinhole image.
#include "lancer/io/scene_json.h"
#include "lancer/render/renderer.h"
#include "lancer/scene/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace lancer {
namespace {

// the emitter's angular radius: its pinhole image is a disk of point_radius / tan(fov/2) * H/2 pixels
constexpr double point_radius = 0.004;

/// A small emissive sphere at distance z in front of a camera focused at `focus`.
Scene point_scene(double z, float aperture, float focus, int blades = 0) {
  Scene s;
  Material m;
  m.albedo = Rgb(0.0f);
  m.emission = Rgb(1000.0f);
  s.materials.push_back(m);
  s.spheres.push_back({DVec3(0.0, 0.0, -z), point_radius * z});
  Shape sh;
  sh.kind = GeometryKind::Sphere;
  s.shapes.push_back(sh);
  s.camera.position = DVec3(0.0);
  s.camera.look_at = DVec3(0, 0, -1);
  s.camera.fov_y_degrees = 20.0f;
  s.camera.aperture_radius = aperture;
  s.camera.focus_distance = focus;
  s.camera.blades = blades;
  s.render.width = s.render.height = 95;  // odd: the point projects to a pixel centre
  s.render.spp = 64;
  s.render.light_samples = 0;
  return s;
}

/// Diameter in pixels of the blur spot: for a uniform disk of radius R blurred by the sphere's
/// own image (radius r_img) and seen through square pixels, the intensity-weighted mean of r^2
/// about the centroid is R^2 / 2 + r_img^2 / 2 + 1/6.
double spot_diameter(const Film& f) {
  const double r_img = point_radius / std::tan(10.0 * M_PI / 180.0) * f.height() / 2.0;
  double sum = 0, cx = 0, cy = 0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      const double v = f.pixel(x, y).g;
      sum += v, cx += v * (x + 0.5), cy += v * (y + 0.5);
    }
  cx /= sum, cy /= sum;
  double r2 = 0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) r2 += f.pixel(x, y).g * ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy));
  return 2.0 * std::sqrt(std::max(0.0, 2.0 * (r2 / sum - 1.0 / 6.0) - r_img * r_img));
}

TEST(ThinLens, CircleOfConfusionMatchesTheThinLensFormula) {
  const float aperture = 0.1f, focus = 4.0f;
  const double tan_half = std::tan(10.0 * M_PI / 180.0);
  for (double z : {2.5, 3.0, 6.0, 9.0}) {
    Scene s = point_scene(z, aperture, focus);
    s.commit();
    const RenderOutput out = render_image(s, render_options_for(s.render));
    // diameter on the focal plane 2A|z - F|/z, in pixels of an image 2 F tan(fov/2) high
    const double expected = 2.0 * aperture * std::abs(z - focus) / z / (2.0 * focus * tan_half) * s.render.height;
    const double measured = spot_diameter(out.film);
    std::printf("point at z %.1f: circle of confusion %.2f px, thin-lens formula %.2f px\n", z, measured, expected);
    EXPECT_NEAR(measured, expected, 1.0) << "z " << z;
    EXPECT_GT(expected, 4.0);
  }
}

TEST(ThinLens, FocalPlaneStaysSharpAndApertureZeroIsThePinhole) {
  // in focus, the point's image is as small with a wide aperture as through a pinhole
  Scene sharp = point_scene(4.0, 0.1f, 4.0f), pin = point_scene(4.0, 0.0f, 4.0f);
  sharp.commit();
  pin.commit();
  const double d_lens = spot_diameter(render_image(sharp, render_options_for(sharp.render)).film);
  const double d_pin = spot_diameter(render_image(pin, render_options_for(pin.render)).film);
  EXPECT_NEAR(d_lens, d_pin, 0.2);
  EXPECT_LT(d_lens, 1.0);

  Scene pinhole = default_scene(), zero = default_scene();
  zero.camera.aperture_radius = 0.0f;
  zero.camera.focus_distance = 2.0f;
  for (Scene* s : {&pinhole, &zero}) {
    s->render.width = s->render.height = 32;
    s->commit();
  }
  EXPECT_FALSE(zero.camera_rays().has_aperture());
  EXPECT_EQ(render_image(pinhole, {}).film.rgb(), render_image(zero, {}).film.rgb());
}

TEST(ThinLens, PolygonalApertureSamplesLieInThePolygon) {
  for (int blades : {3, 5, 6}) {
    const float apothem = std::cos(float(M_PI) / float(blades));
    for (int i = 0; i < 1000; ++i) {
      const Vec2 p = sample_aperture(Vec2(float(i % 37) / 37.0f, float(i / 37) / 28.0f), blades);
      const float r = glm::length(p);
      ASSERT_LE(r, 1.0f + 1e-5f);
      // inside every edge of the inscribed polygon
      const float angle = std::atan2(p.y, p.x);
      const float sector = 2.0f * float(M_PI) / float(blades);
      const float local = std::fmod(angle + 2.0f * float(M_PI), sector) - 0.5f * sector;
      EXPECT_LE(r * std::cos(local), apothem + 1e-4f);
    }
  }
}

}  // namespace
}  // namespace lancer
