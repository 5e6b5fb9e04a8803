// Camera rays: a right-handed basis looking along forward, +y up on the image.
#include "lancer/scene/camera.h"

#include <cmath>

namespace lancer {

CameraRays::CameraRays(const Camera& camera, int width, int height) {
  const DVec3 forward = glm::normalize(camera.look_at - camera.position);
  const DVec3 right = glm::normalize(glm::cross(forward, camera.up));
  const DVec3 up = glm::cross(right, forward);
  m_projection = camera.projection;
  m_forward = Vec3(forward);
  m_right = Vec3(right);
  m_up = Vec3(up);
  m_half_y = camera.projection == Projection::Perspective
                 ? static_cast<float>(std::tan(glm::radians(double(camera.fov_y_degrees)) * 0.5))
                 : camera.half_height;
  m_half_x = m_half_y * float(width) / float(height);
  m_inv_width = 1.0f / float(width);
  m_inv_height = 1.0f / float(height);
  m_near = camera.near_clip;
}

Ray CameraRays::generate(float x, float y) const {
  const float sx = (2.0f * x * m_inv_width - 1.0f) * m_half_x;
  const float sy = (1.0f - 2.0f * y * m_inv_height) * m_half_y;
  Ray ray;
  if (m_projection == Projection::Perspective) {
    ray.o = Vec3(0.0f);
    ray.d = glm::normalize(m_forward + sx * m_right + sy * m_up);
    ray.tmin = m_near / glm::dot(ray.d, m_forward);
  } else {
    ray.o = sx * m_right + sy * m_up;
    ray.d = m_forward;
    ray.tmin = m_near;
  }
  return ray;
}

}  // namespace lancer
