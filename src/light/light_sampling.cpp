#include "lancer/light/light_sampling.h"

#include <cmath>

namespace lancer {

bool parse_light_sampling(const std::string& name, LightSampling& s) {
  if (name == "area") s = LightSampling::Area;
  else if (name == "solid-angle") s = LightSampling::SolidAngle;
  else if (name == "auto") s = LightSampling::Auto;
  else return false;
  return true;
}

const char* light_sampling_name(LightSampling s) {
  switch (s) {
    case LightSampling::Area: return "area";
    case LightSampling::Auto: return "auto";
    default: return "solid-angle";
  }
}

LightSampling resolve_light_sampling(LightSampling s, float area, const Vec3& centre, const Vec3& normal, const Vec3& x) {
  if (s != LightSampling::Auto) return s;
  const Vec3 d = centre - x;
  const float d2 = glm::dot(d, d);
  // area |cos| / d^2 >= threshold, without dividing (d2 = 0: on the light's centre, solid angle)
  const float cos_d = std::abs(glm::dot(d, normal));  // |cos theta_light| * |d|
  return area * cos_d >= auto_solid_angle_threshold * d2 * std::sqrt(d2) ? LightSampling::SolidAngle : LightSampling::Area;
}

}  // namespace lancer
