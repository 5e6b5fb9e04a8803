// Pinhole camera rays: a right-handed basis looking along forward, +y up on the image.
#include "lancer/scene/camera.h"

#include <cmath>

namespace lancer {

CameraRays::CameraRays(const Camera& camera, int width, int height) {
  const DVec3 forward = glm::normalize(camera.look_at - camera.position);
  const DVec3 right = glm::normalize(glm::cross(forward, camera.up));
  const DVec3 up = glm::cross(right, forward);
  m_forward = Vec3(forward);
  m_right = Vec3(right);
  m_up = Vec3(up);
  m_tan_half_y = static_cast<float>(std::tan(glm::radians(double(camera.fov_y_degrees)) * 0.5));
  m_tan_half_x = m_tan_half_y * float(width) / float(height);
  m_inv_width = 1.0f / float(width);
  m_inv_height = 1.0f / float(height);
}

Ray CameraRays::generate(float x, float y) const {
  const float sx = (2.0f * x * m_inv_width - 1.0f) * m_tan_half_x;
  const float sy = (1.0f - 2.0f * y * m_inv_height) * m_tan_half_y;
  Ray ray;
  ray.o = Vec3(0.0f);
  ray.d = glm::normalize(m_forward + sx * m_right + sy * m_up);
  return ray;
}

}  // namespace lancer
