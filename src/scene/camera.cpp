// Camera rays: a right-handed basis looking along forward, +y up on the image.
#include "lancer/scene/camera.h"

#include <algorithm>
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
  if (camera.projection == Projection::Perspective && camera.aperture_radius > 0.0f) {
    m_aperture = camera.aperture_radius;
    m_focus = camera.focus_distance > 0.0f ? camera.focus_distance
                                           : float(glm::dot(camera.look_at - camera.position, forward));
    m_blades = camera.blades >= 3 ? camera.blades : 0;
  }
}

Vec2 sample_aperture(const Vec2& u, int blades) {
  if (blades >= 3) {
    // a triangle of the polygon by u.x, then a uniform point in it
    const float fb = u.x * float(blades);
    const int k = std::min(int(fb), blades - 1);
    const float ux = fb - float(k);
    const float a0 = 2.0f * pi * float(k) / float(blades), a1 = 2.0f * pi * float(k + 1) / float(blades);
    const float su = std::sqrt(ux);
    const float b1 = su * (1.0f - u.y), b2 = su * u.y;
    return b1 * Vec2(std::cos(a0), std::sin(a0)) + b2 * Vec2(std::cos(a1), std::sin(a1));
  }
  // Shirley-Chiu concentric mapping
  const float a = 2.0f * u.x - 1.0f, b = 2.0f * u.y - 1.0f;
  if (a == 0.0f && b == 0.0f) return Vec2(0.0f);
  float r, phi;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = (pi / 4.0f) * (b / a);
  } else {
    r = b;
    phi = pi / 2.0f - (pi / 4.0f) * (a / b);
  }
  return Vec2(r * std::cos(phi), r * std::sin(phi));
}

Ray CameraRays::generate(float x, float y, const Vec2& lens) const {
  const float sx = (2.0f * x * m_inv_width - 1.0f) * m_half_x;
  const float sy = (1.0f - 2.0f * y * m_inv_height) * m_half_y;
  Ray ray;
  if (m_projection == Projection::Perspective) {
    ray.o = Vec3(0.0f);
    ray.d = glm::normalize(m_forward + sx * m_right + sy * m_up);
    if (m_aperture > 0.0f) {
      // thin lens: every ray through the lens meets the pinhole ray on the focal plane
      const Vec3 focus = ray.d * (m_focus / glm::dot(ray.d, m_forward));
      const Vec2 l = m_aperture * sample_aperture(lens, m_blades);
      ray.o = l.x * m_right + l.y * m_up;
      ray.d = glm::normalize(focus - ray.o);
    }
    ray.tmin = m_near / glm::dot(ray.d, m_forward);
  } else {
    ray.o = sx * m_right + sy * m_up;
    ray.d = m_forward;
    ray.tmin = m_near;
  }
  return ray;
}

}  // namespace lancer
