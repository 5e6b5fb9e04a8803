// Perspective (pinhole) and orthographic cameras: world-space description and the render-space
// ray generator.
#pragma once

#include "lancer/core/math.h"
#include "lancer/core/ray.h"

#include <cstdint>

namespace lancer {

enum class Projection : uint8_t { Perspective, Orthographic };

/// The camera as loaded, in world space.
struct Camera {
  Projection projection = Projection::Perspective;
  DVec3 position{0.0, 0.0, 5.0};
  DVec3 look_at{0.0};
  DVec3 up{0.0, 1.0, 0.0};
  float fov_y_degrees = 40.0f;   // perspective: full vertical field of view
  float half_height = 1.0f;      // orthographic: half the view's height in scene units (glTF ymag)
  float near_clip = 0.0f;        // distance along the view axis where rays start
};

/// Generates primary rays in render space, where the camera sits at the origin.
class CameraRays {
 public:
  CameraRays() = default;
  /// The image aspect is width / height.
  CameraRays(const Camera& camera, int width, int height);

  /// Ray through film position (x, y) in pixels, (0, 0) = top-left corner of the image.
  Ray generate(float x, float y) const;

  Vec3 forward() const { return m_forward; }

 private:
  Projection m_projection = Projection::Perspective;
  Vec3 m_forward{0.0f, 0.0f, -1.0f};
  Vec3 m_right{1.0f, 0.0f, 0.0f};
  Vec3 m_up{0.0f, 1.0f, 0.0f};
  float m_half_y = 0.36f;  // tan(fov/2) for perspective, half height for orthographic
  float m_half_x = 0.36f;
  float m_inv_width = 1.0f;
  float m_inv_height = 1.0f;
  float m_near = 0.0f;
};

}  // namespace lancer
