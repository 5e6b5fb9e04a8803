// Linear RGB radiance and reflectance (linear sRGB primaries); display encoding lives in io/.
#pragma once

#include "lancer/core/math.h"

namespace lancer {

using Rgb = glm::vec3;

inline float luminance(const Rgb& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

}  // namespace lancer
