// Samplers: regular grids, correlated multi-jittered strata (Kensler, "Correlated Multi-Jittered
// Sampling", Pixar technical memo 13-01, 2013), independent hashing, Owen-scrambled Sobol, and
// ZSobol (Owen-scrambled Sobol over Morton-ordered pixels, render/zsobol.h).
#include "lancer/render/sampler.h"

#include "lancer/core/hash.h"
#include "lancer/render/zsobol.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>

namespace lancer {
namespace {

/// A hash-based permutation of [0, l) selected by p (Kensler 2013, listing 3).
uint32_t permute(uint32_t i, uint32_t l, uint32_t p) {
  const uint32_t w = std::bit_ceil(l) - 1;  // l - 1 with every bit below its highest set
  do {
    i ^= p;
    i *= 0xe170893dU;
    i ^= p >> 16;
    i ^= (i & w) >> 4;
    i ^= p >> 8;
    i *= 0x0929eb3fU;
    i ^= p >> 23;
    i ^= (i & w) >> 1;
    i *= 1U | p >> 27;
    i *= 0x6935fa69U;
    i ^= (i & w) >> 11;
    i *= 0x74dcb303U;
    i ^= (i & w) >> 2;
    i *= 0x9e501cc3U;
    i ^= (i & w) >> 2;
    i *= 0xc860a3dfU;
    i &= w;
    i ^= i >> 5;
  } while (i >= l);
  return (i + p) % l;
}

/// A rank-1 lattice generator for n points: the integer nearest n (sqrt(5) - 1) / 2 that is coprime to n.
uint32_t lattice_generator(uint32_t n) {
  uint32_t g = std::max(1U, uint32_t(std::lround(double(n) * 0.6180339887498949)));
  while (std::gcd(g, n) != 1) ++g;
  return g;
}

float rand_float(uint32_t i, uint32_t p) {
  i ^= p;
  i ^= i >> 17;
  i ^= i >> 10;
  i *= 0xb36534e5U;
  i ^= i >> 12;
  i ^= i >> 21;
  i *= 0x93fc4795U;
  i ^= 0xdf6e307fU;
  i ^= i >> 17;
  i *= 1U | p >> 18;
  return unit_float(i);
}

}  // namespace

Vec2 cmj_2d(uint32_t s, uint32_t n, uint32_t p) {
  const uint32_t m = std::max(1U, uint32_t(std::sqrt(float(n))));
  const uint32_t k = (n + m - 1) / m;  // m columns, k rows, m*k >= n
  s = permute(s, n, p * 0x51633e2dU);
  const uint32_t sx = permute(s % m, m, p * 0x68bc21ebU);
  const uint32_t sy = permute(s / m, k, p * 0x02e5be93U);
  const float jx = rand_float(s, p * 0x967a889bU);
  const float jy = rand_float(s, p * 0x368cc8b7U);
  const float x = (float(sx) + (float(sy) + jx) / float(k)) / float(m);
  const float y = (float(s) + jy) / float(n);
  return Vec2(std::min(x, 0x1.fffffep-1f), std::min(y, 0x1.fffffep-1f));
}

namespace {

uint32_t reverse_bits(uint32_t x) {
  x = ((x >> 1) & 0x55555555U) | ((x & 0x55555555U) << 1);
  x = ((x >> 2) & 0x33333333U) | ((x & 0x33333333U) << 2);
  x = ((x >> 4) & 0x0F0F0F0FU) | ((x & 0x0F0F0F0FU) << 4);
  x = ((x >> 8) & 0x00FF00FFU) | ((x & 0x00FF00FFU) << 8);
  return (x >> 16) | (x << 16);
}

// Burley, "Practical Hash-based Owen Scrambling", JCGT 9(4), 2020
uint32_t laine_karras_permutation(uint32_t x, uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cU;
  x ^= x * 0xb82f1e52U;
  x ^= x * 0xc7afe638U;
  x ^= x * 0x8d22f6e6U;
  return x;
}

uint32_t nested_uniform_scramble(uint32_t x, uint32_t seed) {
  return reverse_bits(laine_karras_permutation(reverse_bits(x), seed));
}

// the second Sobol dimension (primitive polynomial x + 1); the first is the bit reversal. The
// map is linear over GF(2): bit k of i contributes direction number v_k, so four tables of the
// XORs of each byte's direction numbers give it in four lookups (the scrambled index has all 32
// bits set, where a bit loop takes 32 steps).
struct SobolDimension1Tables {
  uint32_t byte[4][256];
  SobolDimension1Tables() {
    uint32_t v[32];
    v[0] = 1U << 31;
    for (int k = 1; k < 32; ++k) v[k] = v[k - 1] ^ (v[k - 1] >> 1);
    for (int j = 0; j < 4; ++j) {
      for (uint32_t b = 0; b < 256; ++b) {
        uint32_t r = 0;
        for (int k = 0; k < 8; ++k)
          if (b & (1U << k)) r ^= v[8 * j + k];
        byte[j][b] = reverse_bits(r);  // stored bit-reversed: what the scramble takes
      }
    }
  }
};

const SobolDimension1Tables sobol_tables;

/// reverse_bits(sobol_dimension_1(i)) (bit reversal is linear too, so the tables hold it).
uint32_t sobol_dimension_1_reversed(uint32_t i) {
  const auto& t = sobol_tables.byte;
  return t[0][i & 255U] ^ t[1][(i >> 8) & 255U] ^ t[2][(i >> 16) & 255U] ^ t[3][i >> 24];
}

constexpr float to_unit(uint32_t x) { return float(x >> 8) * 0x1p-24f; }

}  // namespace

Vec2 sobol_owen_2d(uint32_t index, uint32_t seed) {
  // nested_uniform_scramble(x, s) = reverse(LK(reverse(x), s)); the reversals that cancel are left out:
  // x = scramble(reverse(index)), y = scramble(sobol_dimension_1(index)) for the shuffled index
  return sobol_scrambled_2d(nested_uniform_scramble(index, seed), hash_combine(seed, 0), hash_combine(seed, 1));
}

Vec2 sobol_scrambled_2d(uint32_t index, uint32_t seed_x, uint32_t seed_y) {
  const uint32_t x = reverse_bits(laine_karras_permutation(index, seed_x));
  const uint32_t y = reverse_bits(laine_karras_permutation(sobol_dimension_1_reversed(index), seed_y));
  return Vec2(to_unit(x), to_unit(y));
}

float sobol_scrambled_1d(uint32_t index, uint32_t seed) { return to_unit(reverse_bits(laine_karras_permutation(index, seed))); }

namespace {

/// The smallest k with 2^k >= n.
uint32_t ceil_log2(uint32_t n) {
  uint32_t k = 0;
  while ((uint64_t(1) << k) < n) ++k;
  return k;
}

}  // namespace

void Sampler::start(int px, int py, int sample_index) {
  m_pixel_hash = hash_combine(hash_combine(hash_u32(m_seed), uint32_t(px)), uint32_t(py));
  m_morton = morton_2d(uint32_t(px), uint32_t(py));
  m_sample = uint32_t(sample_index);
  m_dimension = first_free_dimension;
}

// its own domain ("keys"), apart from the dimensions' pattern seeds hash_combine(m_pixel_hash, d)
uint32_t Sampler::sample_key() const { return hash_combine(hash_combine(m_pixel_hash, 0x6b657973U), m_sample); }

float Sampler::get_1d_at(uint32_t dimension, uint32_t sub, uint32_t count) const {
  const uint32_t pattern = hash_combine(m_pixel_hash, 2 * dimension + 1);
  const uint32_t n = m_spp * count, i = m_sample * count + sub;
  switch (m_kind) {
    case SamplerKind::Regular: return (float(permute(i, n, pattern)) + 0.5f) / float(n);
    case SamplerKind::Stratified:
      return std::min((float(permute(i, n, pattern * 0x51633e2dU)) + rand_float(i, pattern)) / float(n), 0x1.fffffep-1f);
    case SamplerKind::Sobol: return to_unit(nested_uniform_scramble(reverse_bits(nested_uniform_scramble(i, pattern)), pattern ^ 0x9e3779b9U));
    case SamplerKind::ZSobol: {
      // one scramble per dimension for all pixels; the pixels differ by their block of indices
      const uint32_t key = hash_combine(hash_u32(m_seed), 2 * dimension + 1);
      return sobol_scrambled_1d(zsobol_index(m_morton, i, ceil_log2(n), key), hash_combine(key, 0));
    }
    default: return unit_float(hash_combine(pattern, i));
  }
}

Vec2 Sampler::get_2d_at(uint32_t dimension, uint32_t sub, uint32_t count) const {
  const uint32_t pattern = hash_combine(m_pixel_hash, 2 * dimension);
  const uint32_t n = m_spp * count, i = m_sample * count + sub;
  switch (m_kind) {
    case SamplerKind::Regular: {
      // cell centres of an m x m grid when n is a square; otherwise of a rank-1 lattice
      // ((c + 1/2) / n, ((c g mod n) + 1/2) / n) with g near n / golden ratio and coprime to n:
      // every row and column of the n x n grid holds one point, so the points' mean is the cell's
      // centre for any n (an m x k grid with m k > n leaves cells empty); cells are visited in a
      // per-pixel shuffled order
      const uint32_t c = permute(i, n, pattern);
      const uint32_t m = uint32_t(std::lround(std::sqrt(double(n))));
      if (m * m == n) return Vec2((float(c % m) + 0.5f) / float(m), (float(c / m) + 0.5f) / float(m));
      const uint32_t g = lattice_generator(n);
      return Vec2((float(c) + 0.5f) / float(n), (float(uint32_t((uint64_t(c) * g) % n)) + 0.5f) / float(n));
    }
    case SamplerKind::Stratified: return cmj_2d(i, n, pattern);
    case SamplerKind::Sobol: return sobol_owen_2d(i, pattern);
    case SamplerKind::ZSobol: {
      const uint32_t key = hash_combine(hash_u32(m_seed), 2 * dimension);
      return sobol_scrambled_2d(zsobol_index(m_morton, i, ceil_log2(n), key), hash_combine(key, 0), hash_combine(key, 1));
    }
    default:
      return Vec2(unit_float(hash_combine(pattern, i)), unit_float(hash_combine(pattern ^ 0x5bd1e995U, i)));
  }
}

}  // namespace lancer
