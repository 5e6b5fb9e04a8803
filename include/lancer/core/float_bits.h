// Floating-point error bounds (pbrt's gamma) and ulp stepping for robust ray origins.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace lancer {

constexpr float machine_epsilon = std::numeric_limits<float>::epsilon() * 0.5f;

/// Bound on the relative error of n chained float operations: n*eps / (1 - n*eps).
constexpr float gamma_bound(int n) { return (n * machine_epsilon) / (1 - n * machine_epsilon); }

/// The next representable float above v (v itself for +inf).
inline float next_float_up(float v) {
  if (std::isinf(v) && v > 0.0f) return v;
  if (v == -0.0f) v = 0.0f;
  uint32_t bits = std::bit_cast<uint32_t>(v);
  bits = v >= 0 ? bits + 1 : bits - 1;
  return std::bit_cast<float>(bits);
}

/// The next representable float below v (v itself for -inf).
inline float next_float_down(float v) {
  if (std::isinf(v) && v < 0.0f) return v;
  if (v == 0.0f) v = -0.0f;
  uint32_t bits = std::bit_cast<uint32_t>(v);
  bits = v > 0 ? bits - 1 : bits + 1;
  return std::bit_cast<float>(bits);
}

}  // namespace lancer
