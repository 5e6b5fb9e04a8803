// Private to src/light: the steps every area light shares when it turns a point into a sample.
#pragma once

#include "lancer/light/light_sample.h"

#include <cmath>

namespace lancer {

// below this solid angle (sr) the spherical parametrisations lose precision; area sampling is
// then as good (pbrt-v4 uses the same kind of cut-off)
constexpr float min_spherical_solid_angle = 3e-4f;

/// Fills direction and distance for the point s.p (normal s.n) seen from x, turns the normal to
/// face x for two-sided lights, and converts an area density to solid angle (pdf_area > 0;
/// pdf_area = 0 keeps s.pdf); false when a one-sided light faces away or x is on it.
inline bool finish_area_sample(LightSample& s, const Vec3& x, float pdf_area, bool two_sided) {
  const Vec3 d = s.p - x;
  const float dist2 = glm::dot(d, d);
  if (!(dist2 > 0.0f)) return false;
  s.distance = std::sqrt(dist2);
  s.wi = d / s.distance;
  float cos_l = -glm::dot(s.n, s.wi);
  if (cos_l < 0.0f) {
    if (!two_sided) return false;
    cos_l = -cos_l;
    s.n = -s.n;
  }
  if (!(cos_l > 0.0f)) return false;
  if (pdf_area > 0.0f) s.pdf = pdf_area * dist2 / cos_l;
  return s.pdf > 0.0f && std::isfinite(s.pdf);
}

/// dist^2 / |cos| at the light point y (normal n_y) seen from x; 0 when x cannot see that side.
inline float area_to_solid_angle(const Vec3& x, const Vec3& y, const Vec3& n_y, bool two_sided) {
  const Vec3 d = y - x;
  const float dist2 = glm::dot(d, d);
  if (!(dist2 > 0.0f)) return 0.0f;
  float cos_l = -glm::dot(n_y, d) / std::sqrt(dist2);
  if (cos_l <= 0.0f) {
    if (!two_sided) return 0.0f;
    cos_l = -cos_l;
  }
  return cos_l > 0.0f ? dist2 / cos_l : 0.0f;
}

/// Where the ray x + t wi (t > 0) meets the plane through p with normal n; false when parallel or behind.
inline bool ray_plane(const Vec3& x, const Vec3& wi, const Vec3& p, const Vec3& n, Vec3& hit) {
  const float denom = glm::dot(wi, n);
  if (denom == 0.0f) return false;
  const float t = glm::dot(p - x, n) / denom;
  if (!(t > 0.0f)) return false;
  hit = x + t * wi;
  return true;
}

}  // namespace lancer
