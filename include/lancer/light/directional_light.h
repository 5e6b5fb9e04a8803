// A directional light (a delta direction at infinity): constant irradiance.
#pragma once

#include "lancer/light/light_sample.h"

namespace lancer {

struct DirectionalLight {
  Vec3 direction{0.0f, -1.0f, 0.0f};  // the way the light travels (unit)
  Rgb irradiance{1.0f};               // on a surface facing it
};

inline LightSample sample(const DirectionalLight& l, const Vec3&) {
  LightSample s;
  s.wi = -l.direction;
  s.radiance = l.irradiance;
  s.pdf = 1.0f;
  s.delta = true;
  s.infinite = true;
  return s;
}
/// Not used to choose among lights (it has no finite power): 0.
inline float power(const DirectionalLight&) { return 0.0f; }

}  // namespace lancer
