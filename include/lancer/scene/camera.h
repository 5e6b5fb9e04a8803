// Perspective pinhole camera: world-space description and its render-space ray generator.
#pragma once

#include "lancer/core/math.h"
#include "lancer/core/ray.h"

namespace lancer {

/// The camera as loaded, in world space.
struct Camera {
  DVec3 position{0.0, 0.0, 5.0};
  DVec3 look_at{0.0};
  DVec3 up{0.0, 1.0, 0.0};
  float fov_y_degrees = 40.0f;  // full vertical field of view
};

/// Generates primary rays in render space, where the camera sits at the origin.
class CameraRays {
 public:
  CameraRays() = default;
  /// forward/up/right come from the world camera; the image aspect is width / height.
  CameraRays(const Camera& camera, int width, int height);

  /// Ray through film position (x, y) in pixels, (0, 0) = top-left corner of the image.
  Ray generate(float x, float y) const;

  Vec3 forward() const { return m_forward; }

 private:
  Vec3 m_forward{0.0f, 0.0f, -1.0f};
  Vec3 m_right{1.0f, 0.0f, 0.0f};
  Vec3 m_up{0.0f, 1.0f, 0.0f};
  float m_tan_half_y = 0.36f;
  float m_tan_half_x = 0.36f;
  float m_inv_width = 1.0f;
  float m_inv_height = 1.0f;
};

}  // namespace lancer
