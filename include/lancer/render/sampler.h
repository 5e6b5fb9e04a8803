// Per-pixel sample generation, deterministic in (pixel, sample index, seed) and thread-independent.
#pragma once

#include "lancer/core/math.h"

#include <cstdint>
#include <string>

namespace lancer {

enum class SamplerKind : uint8_t {
  Independent,  // uniform random in every dimension
  Stratified,   // correlated multi-jittered (Kensler 2013): stratified for any sample count
};

/// Parses "independent" / "stratified"; false for anything else.
bool parse_sampler_kind(const std::string& name, SamplerKind& kind);
const char* sampler_name(SamplerKind kind);

/// One sample of one pixel; each call of get_* moves to the next, decorrelated dimension.
class Sampler {
 public:
  Sampler(SamplerKind kind, int spp, uint32_t seed) : m_kind(kind), m_spp(uint32_t(spp)), m_seed(seed) {}

  void start(int px, int py, int sample_index);
  float get_1d();
  Vec2 get_2d();

 private:
  SamplerKind m_kind;
  uint32_t m_spp;
  uint32_t m_seed;
  uint32_t m_pixel_hash = 0;
  uint32_t m_sample = 0;
  uint32_t m_dimension = 0;
};

/// Kensler's correlated multi-jittered point s of n in [0,1)^2 for pattern p.
Vec2 cmj_2d(uint32_t s, uint32_t n, uint32_t p);

}  // namespace lancer
