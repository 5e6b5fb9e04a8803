// A ray in render space: origin, (not necessarily unit) direction and parametric extent.
#pragma once

#include "lancer/core/math.h"

#include <limits>

namespace lancer {

struct Ray {
  Vec3 o{0.0f};
  Vec3 d{0.0f, 0.0f, -1.0f};
  float tmin = 0.0f;  // camera near clipping; secondary rays start at 0 (their origins are offset)
  float tmax = std::numeric_limits<float>::infinity();
  float time = 0.0f;  // in [0, 1] over the shutter interval; secondary rays keep their parent's

  Vec3 at(float t) const { return o + t * d; }
};

}  // namespace lancer
