// Filter weights (pbrt-v3 ch. 7.8 forms).
#include "lancer/render/filter.h"

#include <cmath>

namespace lancer {
namespace {

// Mitchell-Netravali with B = C = 1/3, on [-2, 2]
float mitchell_1d(float x) {
  constexpr float b = 1.0f / 3.0f, c = 1.0f / 3.0f;
  x = std::abs(x);
  if (x <= 1.0f) return ((12 - 9 * b - 6 * c) * x * x * x + (-18 + 12 * b + 6 * c) * x * x + (6 - 2 * b)) / 6.0f;
  if (x <= 2.0f) return ((-b - 6 * c) * x * x * x + (6 * b + 30 * c) * x * x + (-12 * b - 48 * c) * x + (8 * b + 24 * c)) / 6.0f;
  return 0.0f;
}

}  // namespace

float PixelFilter::eval_1d(float d) const {
  if (!(d > -radius && d <= radius)) return 0.0f;
  switch (kind) {
    case FilterKind::Box: return 1.0f;
    case FilterKind::Tent: return std::max(0.0f, 1.0f - std::abs(d) / radius);
    case FilterKind::Gaussian: {
      const float sigma = radius / 3.0f, a = 1.0f / (2.0f * sigma * sigma);
      return std::max(0.0f, std::exp(-a * d * d) - std::exp(-a * radius * radius));
    }
    case FilterKind::Mitchell: return mitchell_1d(2.0f * d / radius);
  }
  return 0.0f;
}

float default_filter_radius(FilterKind kind) {
  switch (kind) {
    case FilterKind::Tent: return 1.0f;
    case FilterKind::Gaussian: return 1.5f;
    case FilterKind::Mitchell: return 2.0f;
    default: return 0.5f;
  }
}

}  // namespace lancer
