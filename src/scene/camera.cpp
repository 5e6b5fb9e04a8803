// Camera rays: a right-handed basis looking along forward, +y up on the image.
#include "lancer/scene/camera.h"

#include <algorithm>
#include <cmath>

namespace lancer {

void frame_box(Camera& cam, const DVec3& lo, const DVec3& hi, double aspect) {
  const DVec3 centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  const double tan_y = std::tan(glm::radians(0.5 * double(cam.fov_y_degrees))) / 1.05, tan_x = tan_y * aspect;
  // a corner (dx, dy, dz) from the centre is in view when |dx| <= tan_x (d - dz) and |dy| <= tan_y (d - dz)
  double distance = 0.0;
  for (const double dz : {-half.z, half.z}) distance = std::max(distance, dz + std::max(half.x / tan_x, half.y / tan_y));
  // and the camera stays outside the box
  distance = std::max(distance, half.z + 1e-3 * std::max(glm::length(half), 1e-6));
  cam.projection = Projection::Perspective;
  cam.position = centre + DVec3(0.0, 0.0, distance);
  cam.look_at = centre;
  cam.up = DVec3(0.0, 1.0, 0.0);
}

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

CameraRays::CameraRays(const Camera& camera, int width, int height, double open, double close, const DVec3& origin)
    : CameraRays(camera, width, height) {
  if (camera.motion.size() < 2 || !(close > open)) return;
  for (const CameraKey& k : camera.motion) {
    const DVec3 f = glm::normalize(k.look_at - k.position);
    const DVec3 r = glm::normalize(glm::cross(f, k.up));
    const DVec3 u = glm::cross(r, f);
    m_key_times.push_back(float((k.time - open) / (close - open)));
    m_key_positions.push_back(Vec3(k.position - origin));
    m_key_orientations.push_back(glm::quat_cast(Mat3(Vec3(r), Vec3(u), Vec3(-f))));
  }
}

void CameraRays::set_far(const DVec3& eye, double advance) {
  m_far = true;
  m_eye = eye;
  m_advance = advance;
  m_dforward = glm::normalize(DVec3(m_forward));
  m_dright = glm::normalize(DVec3(m_right));
  m_dup = glm::normalize(glm::cross(m_dright, m_dforward));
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

void CameraRays::pose_at(float time, Vec3& eye, Vec3& right, Vec3& up, Vec3& forward) const {
  forward = m_forward, right = m_right, up = m_up, eye = Vec3(0.0f);
  if (m_key_times.empty()) return;
  // the pose at this time: positions linearly, orientations by slerp
  size_t i = 0;
  while (i + 2 < m_key_times.size() && time > m_key_times[i + 1]) ++i;
  const float span = m_key_times[i + 1] - m_key_times[i];
  const float f = span > 0.0f ? std::clamp((time - m_key_times[i]) / span, 0.0f, 1.0f) : 0.0f;
  eye = glm::mix(m_key_positions[i], m_key_positions[i + 1], f);
  const Mat3 basis = glm::mat3_cast(glm::slerp(m_key_orientations[i], m_key_orientations[i + 1], f));
  right = basis[0];
  up = basis[1];
  forward = -basis[2];
}

double CameraRays::view_depth(const Vec3& p, float time) const {
  if (m_far) return glm::dot(DVec3(p) - m_eye, m_dforward);
  Vec3 eye, right, up, forward;
  pose_at(time, eye, right, up, forward);
  return glm::dot(DVec3(p) - DVec3(eye), glm::normalize(DVec3(forward)));
}

Ray CameraRays::generate(float x, float y, const Vec2& lens, float time) const {
  const float sx = (2.0f * x * m_inv_width - 1.0f) * m_half_x;
  const float sy = (1.0f - 2.0f * y * m_inv_height) * m_half_y;
  if (m_far) {
    // double precision all the way to a point near the scene
    const double sx = (2.0 * x * m_inv_width - 1.0) * m_half_x, sy = (1.0 - 2.0 * y * m_inv_height) * m_half_y;
    DVec3 o = m_eye, d = m_dforward;
    if (m_projection == Projection::Perspective) {
      d = glm::normalize(m_dforward + sx * m_dright + sy * m_dup);
      if (m_aperture > 0.0f) {
        const DVec3 focus = m_eye + d * (double(m_focus) / glm::dot(d, m_dforward));
        const Vec2 l = m_aperture * sample_aperture(lens, m_blades);
        o = m_eye + double(l.x) * m_dright + double(l.y) * m_dup;
        d = glm::normalize(focus - o);
      }
    } else {
      o = m_eye + sx * m_dright + sy * m_dup;
    }
    const double start = std::max(m_advance, double(m_near));
    Ray ray;
    ray.o = Vec3(o + start * d);
    ray.d = Vec3(d);
    ray.time = time;
    return ray;
  }
  Vec3 forward, right, up, eye;
  pose_at(time, eye, right, up, forward);
  Ray ray;
  ray.time = time;
  if (m_projection == Projection::Perspective) {
    ray.o = Vec3(0.0f);
    ray.d = glm::normalize(forward + sx * right + sy * up);
    if (m_aperture > 0.0f) {
      // thin lens: every ray through the lens meets the pinhole ray on the focal plane
      const Vec3 focus = ray.d * (m_focus / glm::dot(ray.d, forward));
      const Vec2 l = m_aperture * sample_aperture(lens, m_blades);
      ray.o = l.x * right + l.y * up;
      ray.d = glm::normalize(focus - ray.o);
    }
    ray.tmin = m_near / glm::dot(ray.d, forward);
  } else {
    ray.o = sx * right + sy * up;
    ray.d = forward;
    ray.tmin = m_near;
  }
  ray.o += eye;
  return ray;
}

}  // namespace lancer
