// What every light returns when sampled from a point: a direction, the radiance arriving along
// it, its solid-angle density, and where to aim the shadow ray.
#pragma once

#include "lancer/core/color.h"
#include "lancer/core/math.h"

#include <limits>

namespace lancer {

struct LightSample {
  Vec3 wi{0.0f};        // unit direction from the reference point towards the light
  Rgb radiance{0.0f};   // arriving radiance; delta lights: the irradiance on a surface facing them
  float pdf = 0.0f;     // solid-angle density at the reference point; delta lights: 1; 0 = no sample
  float distance = std::numeric_limits<float>::infinity();
  Vec3 p{0.0f}, p_error{0.0f}, n{0.0f};  // area lights: the point, its error bound, its normal facing x
  bool delta = false;   // a point, spot or directional light (no other strategy can find it)
  bool infinite = false;  // at infinity (directional): the shadow ray runs along wi without end
  explicit operator bool() const { return pdf > 0.0f; }
};

/// Where a ray from x along wi meets an area light, for its density in that direction.
struct LightHit {
  Vec3 p{0.0f}, n{0.0f};  // point and front normal
  uint32_t primitive = 0;  // triangle index of a mesh light
};

}  // namespace lancer
