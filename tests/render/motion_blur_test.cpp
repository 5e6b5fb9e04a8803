// Motion blur: streaks as long as the motion during the shutter (moving object, moving vertices,
// moving camera), static objects unchanged by an unrelated moving one, no motion = no time.
#include "lancer/render/renderer.h"
#include "lancer/scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace lancer {
namespace {

constexpr int size = 100;          // pixels
constexpr double view_half = 1.0;  // orthographic half-height: 0.02 units per pixel

/// An emissive sphere of radius 0.05 at the origin, seen by an orthographic camera looking down -z.
Scene streak_scene() {
  Scene s;
  Material m;
  m.albedo = Rgb(0.0f);
  m.emission = Rgb(1.0f);
  s.materials.push_back(m);
  s.spheres.push_back({DVec3(0.0), 0.05});
  Shape sh;
  sh.kind = GeometryKind::Sphere;
  s.shapes.push_back(sh);
  s.camera.projection = Projection::Orthographic;
  s.camera.half_height = float(view_half);
  s.camera.position = DVec3(0, 0, 5);
  s.camera.look_at = DVec3(0.0);
  s.render.width = s.render.height = size;
  s.render.spp = 64;
  s.render.light_samples = 0;
  s.render.shutter_open = 0.0;
  s.render.shutter_close = 0.5;
  return s;
}

/// Length in pixels of the streak along the middle row, at half its plateau: a shape of width w
/// moving by L > w leaves a trapezoid whose width at half height is L.
double streak_length(const Film& f) {
  const int y = size / 2;
  float peak = 0.0f;
  for (int x = 0; x < size; ++x) peak = std::max(peak, f.pixel(x, y).g);
  double plateau = 0.0;
  int n = 0;
  for (int x = 0; x < size; ++x)
    if (f.pixel(x, y).g > 0.6f * peak) plateau += f.pixel(x, y).g, ++n;
  plateau /= std::max(n, 1);
  int above = 0;
  for (int x = 0; x < size; ++x) above += f.pixel(x, y).g >= 0.5 * plateau;
  return double(above);
}

double expected_length(double travel) { return travel / (2.0 * view_half / size); }

TEST(MotionBlur, MovingSphereLeavesAStreakOfLengthVelocityTimesShutter) {
  Scene s = streak_scene();
  const double v = 1.2;  // units per second, shutter 0.5 s: travel 0.6 units = 30 pixels
  s.shapes[0].motion = {{0.0, DVec3(-0.3, 0, 0)}, {0.5, DVec3(-0.3 + v * 0.5, 0, 0)}};
  s.commit();
  ASSERT_TRUE(s.has_motion());
  const double got = streak_length(render_image(s, render_options_for(s.render)).film);
  std::printf("moving sphere: streak %.0f px, expected v s / pixel = %.1f px\n", got, expected_length(v * 0.5));
  EXPECT_NEAR(got, expected_length(v * 0.5), 1.0);
}

TEST(MotionBlur, MovingVerticesAndMovingCameraBlurAsMuch) {
  // a small triangle whose vertices move by 0.4 along x
  Scene tri = streak_scene();
  tri.shapes.clear();
  TriangleMesh m;
  m.positions = {Vec3(-0.05f, -0.05f, 0), Vec3(0.05f, -0.05f, 0), Vec3(0.0f, 0.05f, 0)};
  m.indices = {0, 1, 2};
  std::vector<Vec3> moved = m.positions;
  for (Vec3& p : moved) p.x += 0.4f;
  m.motion_positions = {m.positions, moved};
  tri.meshes.push_back(m);
  tri.shapes.push_back(Shape{});
  tri.commit();
  ASSERT_TRUE(tri.has_motion());
  EXPECT_NEAR(streak_length(render_image(tri, render_options_for(tri.render)).film), expected_length(0.4), 1.0);

  // a static sphere, the camera moving by 0.5 along x
  Scene cam = streak_scene();
  cam.camera.motion = {{0.0, DVec3(-0.25, 0, 5), DVec3(-0.25, 0, 0), DVec3(0, 1, 0)},
                       {0.5, DVec3(0.25, 0, 5), DVec3(0.25, 0, 0), DVec3(0, 1, 0)}};
  cam.camera.position = DVec3(-0.25, 0, 5);
  cam.commit();
  ASSERT_TRUE(cam.has_motion());
  EXPECT_NEAR(streak_length(render_image(cam, render_options_for(cam.render)).film), expected_length(0.5), 1.0);
}

TEST(MotionBlur, StaticObjectsRenderIdenticallyBesideAnUnrelatedMovingObject) {
  auto base = [] {
    Scene s;
    Material white;
    white.albedo = Rgb(0.7f);
    s.materials.push_back(white);
    s.meshes.push_back(make_quad_mesh(Vec3(-2, 0, 2), Vec3(2, 0, 2), Vec3(2, 0, -2), Vec3(-2, 0, -2)));
    s.meshes.push_back(make_box_mesh(Vec3(-0.3f, 0, -0.3f), Vec3(0.3f, 0.6f, 0.3f)));
    Shape floor, box;
    box.geometry = 1;
    s.shapes = {floor, box};
    Light l;
    l.position = DVec3(1, 3, 2);
    l.intensity = Rgb(10.0f);
    s.lights.push_back(l);
    s.camera.position = DVec3(0, 1.5, 3);
    s.camera.look_at = DVec3(0, 0.3, 0);
    s.render.width = s.render.height = 48;
    s.render.spp = 4;
    s.render.shutter_close = 1.0;
    return s;
  };
  Scene still = base(), with_mover = base();
  // an emissive ball crossing the sky in the top rows, far from the box and its shadow
  Material glow;
  glow.albedo = Rgb(0.0f);
  glow.emission = Rgb(3.0f);
  with_mover.materials.push_back(glow);
  with_mover.spheres.push_back({DVec3(0.0), 0.1});
  Shape ball;
  ball.kind = GeometryKind::Sphere;
  ball.material = 1;
  ball.motion = {{0.0, DVec3(-1.5, 1.2, -1.0)}, {1.0, DVec3(1.5, 1.2, -1.0)}};
  with_mover.shapes.push_back(ball);
  still.commit();
  with_mover.commit();
  EXPECT_FALSE(still.has_motion());
  EXPECT_TRUE(with_mover.has_motion());
  const Film a = render_image(still, render_options_for(still.render)).film;
  const Film b = render_image(with_mover, render_options_for(with_mover.render)).film;
  int differing = 0, compared = 0;
  for (int y = 12; y < 48; ++y)  // below the ball's streak
    for (int x = 0; x < 48; ++x) {
      ++compared;
      differing += a.pixel(x, y) != b.pixel(x, y);
    }
  EXPECT_EQ(differing, 0) << "of " << compared;
  int lit_top = 0;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 48; ++x) lit_top += b.pixel(x, y).g > a.pixel(x, y).g;
  EXPECT_GT(lit_top, 10);  // the ball is there, blurred into a streak
}

}  // namespace
}  // namespace lancer
