// Hard case 1 and 9: the same scene scaled from 1e-5 to 1e7, or moved 1e6 from the origin,
// renders the same image; far and near cameras. Fixed epsilons are reported for comparison.
#include "lancer/io/scene_json.h"
#include "stability/stability_support.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace lancer::stability {
namespace {

Scene cornell() {
  Scene s = default_scene();
  s.render.width = s.render.height = 96;
  s.render.spp = 4;
  return s;
}

TEST(Stability, ScaleInvariance) {
  Scene base = cornell();
  const std::vector<float> ref = render(base);
  std::printf("case 1: pixels of 96x96 differing from s = 1 (1e-3 relative): error bounds / eps 1e-4 / eps 1e-2\n");
  for (double s : {1e-5, 1e-3, 1e3, 1e5, 1e7}) {
    int n[3];
    const float eps[3] = {0.0f, 1e-4f, 1e-2f};
    for (int k = 0; k < 3; ++k) {
      Scene sc = cornell();
      transform_scene(sc, glm::scale(DMat4(1.0), DVec3(s)), s * s);
      n[k] = differing_pixels(render(sc, eps[k]), ref);
    }
    std::printf("  scale %-6g %6d %6d %6d\n", s, n[0], n[1], n[2]);
    EXPECT_LE(n[0], 10) << "scale " << s;  // a few edge pixels may flip on sub-ulp geometry
  }
  for (double t : {1e3, 1e5, 1e6}) {
    int n[3];
    const float eps[3] = {0.0f, 1e-4f, 1e-2f};
    for (int k = 0; k < 3; ++k) {
      Scene sc = cornell();
      transform_scene(sc, glm::translate(DMat4(1.0), DVec3(t, -0.5 * t, 0.7 * t)), 1.0);
      n[k] = differing_pixels(render(sc, eps[k]), ref);
    }
    std::printf("  moved %-6g %6d %6d %6d\n", t, n[0], n[1], n[2]);
    EXPECT_LE(n[0], 10) << "translation " << t;
  }
}

TEST(Stability, FarAndNearCamera) {
  // far: the Cornell box seen from 1e6 away with a narrow field of view looks like an
  // orthographic view of the same height (the difference is of order size / distance = 1e-6)
  Scene ortho = cornell();
  ortho.camera.projection = Projection::Orthographic;
  ortho.camera.half_height = 1.1f;
  const std::vector<float> ref = render(ortho);
  Scene far = cornell();
  const DVec3 dir = glm::normalize(far.camera.position - far.camera.look_at);
  far.camera.position = far.camera.look_at + dir * 1e6;
  far.camera.fov_y_degrees = float(2.0 * glm::degrees(std::atan(1.1 / 1e6)));
  const int far_diff = differing_pixels(render(far), ref);
  std::printf("case 9: camera 1e6 away (fov %.2e deg) against an orthographic view: %d of 9216 pixels differ\n",
              double(far.camera.fov_y_degrees), far_diff);
  EXPECT_LE(far_diff, 20);
  // near: a camera 1e-4 above a lit plane, looking down at a slant
  Scene s;
  add_mesh(s, make_quad_mesh(Vec3(-1, 0, 1), Vec3(1, 0, 1), Vec3(1, 0, -1), Vec3(-1, 0, -1)), add_material(s, diffuse(0.5f)));
  Light l;
  l.position = DVec3(0.3, 1.0, -0.2);
  l.intensity = Rgb(1.0f);
  s.lights.push_back(l);
  s.camera.position = DVec3(0, 1e-4, 0);
  s.camera.look_at = DVec3(0, 0, -1e-4);
  s.camera.fov_y_degrees = 60.0f;
  s.render.width = s.render.height = 64;
  s.render.spp = 1;
  const std::vector<float> img = render(s);
  int black = 0, lit = 0;
  for (size_t p = 0; p < img.size(); p += 3) {
    if (img[p + 1] > 0.0f) ++lit;
    else ++black;
  }
  // the lower half of the image sees the plane; none of it may be dark
  std::printf("case 9: camera 1e-4 above a plane: %d lit, %d black pixels\n", lit, black);
  EXPECT_GE(lit, 64 * 32 - 64);
  for (int y = 40; y < 64; ++y)
    for (int x = 0; x < 64; ++x) EXPECT_GT(img[(size_t(y) * 64 + x) * 3 + 1], 0.0f) << x << "," << y;
}

}  // namespace
}  // namespace lancer::stability
