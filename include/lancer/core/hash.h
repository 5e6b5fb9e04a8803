// Stateless integer hashing: every random number is a function of (pixel, sample, dimension, seed).
#pragma once

#include <cstdint>
#include <string_view>

namespace lancer {

/// A 32-bit integer mixer with low bias (Wellons' "lowbias32").
constexpr uint32_t hash_u32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

constexpr uint32_t hash_combine(uint32_t h, uint32_t v) {
  return hash_u32(h ^ (v + 0x9e3779b9U + (h << 6) + (h >> 2)));
}

/// 64-bit FNV-1a of a byte string: fingerprints of scene files and cache keys (not for sampling).
constexpr uint64_t fnv1a_64(std::string_view bytes, uint64_t h = 1469598103934665603ULL) {
  for (char c : bytes) h = (h ^ uint64_t(uint8_t(c))) * 1099511628211ULL;
  return h;
}

/// Uniform float in [0, 1) from the top 24 bits.
constexpr float unit_float(uint32_t x) { return float(x >> 8) * 0x1p-24f; }

}  // namespace lancer
