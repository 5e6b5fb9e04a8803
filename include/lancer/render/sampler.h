// Per-pixel sample generation, deterministic in (pixel, sample index, seed) and thread-independent.
#pragma once

#include "lancer/core/math.h"
#include "lancer/scene/render_settings.h"

#include <cstdint>
#include <string>

namespace lancer {

/// One sample of one pixel. Each dimension (pixel position, lens, time, light, lobe, ...) is a
/// separate, decorrelated pattern over the pixel's samples; a dimension may hold `count`
/// sub-samples per pixel sample (e.g. N light samples), stratified together over spp x count.
class Sampler {
 public:
  Sampler(SamplerKind kind, int spp, uint32_t seed) : m_kind(kind), m_spp(uint32_t(spp)), m_seed(seed) {}

  /// Fixed dimensions of the camera sample, so a scene that adds a lens or motion keeps the
  /// light and lobe samples of every other pixel unchanged; the integrator's start after them.
  static constexpr uint32_t pixel_dimension = 0, lens_dimension = 1, time_dimension = 2, first_free_dimension = 3;

  void start(int px, int py, int sample_index);
  /// The next dimension's id; draw from it with get_*_at.
  uint32_t next_dimension() { return m_dimension++; }
  /// Continues from `dimension` (the wavefront integrator resumes a path vertex's draws).
  void seek(uint32_t dimension) { m_dimension = dimension; }
  float get_1d_at(uint32_t dimension, uint32_t sub = 0, uint32_t count = 1) const;
  Vec2 get_2d_at(uint32_t dimension, uint32_t sub = 0, uint32_t count = 1) const;
  float get_1d() { return get_1d_at(next_dimension()); }
  Vec2 get_2d() { return get_2d_at(next_dimension()); }

  SamplerKind kind() const { return m_kind; }
  /// A hash of (seed, pixel, sample index): the key of the sample's path tree.
  uint32_t sample_key() const;

 private:
  SamplerKind m_kind;
  uint32_t m_spp;
  uint32_t m_seed;
  uint32_t m_pixel_hash = 0;
  uint32_t m_morton = 0;  // the pixel's Z-order index (ZSobol)
  uint32_t m_sample = 0;
  uint32_t m_dimension = 0;
};

/// Kensler's correlated multi-jittered point s of n in [0,1)^2 for pattern p.
Vec2 cmj_2d(uint32_t s, uint32_t n, uint32_t p);

/// Point `index` of the Owen-scrambled Sobol (0,2) sequence for seed.
Vec2 sobol_owen_2d(uint32_t index, uint32_t seed);

/// Point `index` of the Sobol (0,2) sequence, dimension 0 Owen-scrambled with seed_x and
/// dimension 1 with seed_y, without shuffling the index (the ZSobol sampler permutes it itself).
Vec2 sobol_scrambled_2d(uint32_t index, uint32_t seed_x, uint32_t seed_y);
/// Sobol dimension 0 (the radical inverse in base 2) of index, Owen-scrambled with seed.
float sobol_scrambled_1d(uint32_t index, uint32_t seed);

}  // namespace lancer
