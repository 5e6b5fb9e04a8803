// Camera rays: the image centre looks at look_at, corners span the field of view.
#include "lancer/scene/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lancer {
namespace {

TEST(Camera, CentreAndEdgesFollowTheFieldOfView) {
  Camera c;
  c.position = DVec3(1, 2, 3);
  c.look_at = DVec3(1, 2, -7);
  c.fov_y_degrees = 60.0f;
  const CameraRays rays(c, 200, 100);
  const Ray centre = rays.generate(100.0f, 50.0f);
  EXPECT_NEAR(glm::length(centre.d - Vec3(0, 0, -1)), 0.0f, 1e-6f);
  EXPECT_EQ(centre.o, Vec3(0.0f));  // render space: the camera is the origin
  const Ray top = rays.generate(100.0f, 0.0f);
  EXPECT_NEAR(std::atan2(top.d.y, -top.d.z), 30.0 * M_PI / 180.0, 1e-6);
  const Ray right = rays.generate(200.0f, 50.0f);
  EXPECT_NEAR(std::tan(std::atan2(right.d.x, -right.d.z)), 2.0 * std::tan(30.0 * M_PI / 180.0), 1e-6);
}

}  // namespace
}  // namespace lancer
