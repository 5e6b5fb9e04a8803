// Point and spot lights.
#include "lancer/light/point_light.h"

#include <algorithm>
#include <cmath>

namespace lancer {
namespace {

LightSample towards(const Vec3& position, const Vec3& x) {
  LightSample s;
  const Vec3 d = position - x;
  const float dist2 = glm::dot(d, d);
  if (!(dist2 > 0.0f)) return s;  // the point is on the light: no defined direction
  s.distance = std::sqrt(dist2);
  s.wi = d / s.distance;
  s.p = position;
  s.n = -s.wi;
  s.pdf = 1.0f;
  s.delta = true;
  return s;
}

}  // namespace

float range_window(float distance, float range) {
  if (range <= 0.0f) return 1.0f;
  const float r = distance / range;
  return std::clamp(1.0f - r * r * r * r, 0.0f, 1.0f);
}

float spot_falloff(float cos_theta, float cos_inner, float cos_outer) {
  const float scale = 1.0f / std::max(0.001f, cos_inner - cos_outer);
  const float x = std::clamp((cos_theta - cos_outer) * scale, 0.0f, 1.0f);
  return x * x;
}

LightSample sample(const PointLight& l, const Vec3& x) {
  LightSample s = towards(l.position, x);
  if (s) s.radiance = l.intensity * (range_window(s.distance, l.range) / (s.distance * s.distance));
  return s;
}

LightSample sample(const SpotLight& l, const Vec3& x) {
  LightSample s = towards(l.position, x);
  if (!s) return s;
  const float falloff = spot_falloff(glm::dot(-s.wi, l.direction), l.cos_inner, l.cos_outer);
  s.radiance = l.intensity * (falloff * range_window(s.distance, l.range) / (s.distance * s.distance));
  return s;
}

}  // namespace lancer
