// Sampling of delta lights: inverse-square falloff, spot cones, directional irradiance.
#include "lancer/scene/light.h"

#include <algorithm>

namespace lancer {

float spot_falloff(float cos_theta, float cos_inner, float cos_outer) {
  const float scale = 1.0f / std::max(0.001f, cos_inner - cos_outer);
  const float x = std::clamp((cos_theta - cos_outer) * scale, 0.0f, 1.0f);
  return x * x;
}

float range_window(float distance, float range) {
  if (range <= 0.0f) return 1.0f;
  const float r = distance / range;
  const float x = std::clamp(1.0f - r * r * r * r, 0.0f, 1.0f);
  return x * x;
}

LightSample sample_light(const RenderLight& light, const Vec3& p) {
  LightSample s;
  if (light.kind == LightKind::Directional) {
    s.wi = -light.direction;
    s.irradiance = light.intensity;
    s.target = s.wi;
    s.at_infinity = true;
    return s;
  }
  const Vec3 to_light = light.position - p;
  const float dist2 = glm::dot(to_light, to_light);
  if (!(dist2 > 0.0f)) return s;  // the point is on the light: no defined direction
  s.wi = to_light / std::sqrt(dist2);
  s.target = light.position;
  float falloff = 1.0f;
  if (light.kind == LightKind::Spot) {
    falloff = spot_falloff(glm::dot(-s.wi, light.direction), light.cos_inner, light.cos_outer);
  }
  falloff *= range_window(std::sqrt(dist2), light.range);
  s.irradiance = light.intensity * (falloff / dist2);
  return s;
}

}  // namespace lancer
