// Independent and correlated multi-jittered sampling (Kensler, "Correlated Multi-Jittered
// Sampling", Pixar technical memo 13-01, 2013).
#include "lancer/render/sampler.h"

#include "lancer/core/hash.h"

#include <cmath>

namespace lancer {
namespace {

/// A hash-based permutation of [0, l) selected by p (Kensler 2013, listing 3).
uint32_t permute(uint32_t i, uint32_t l, uint32_t p) {
  uint32_t w = l - 1;
  w |= w >> 1;
  w |= w >> 2;
  w |= w >> 4;
  w |= w >> 8;
  w |= w >> 16;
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

bool parse_sampler_kind(const std::string& name, SamplerKind& kind) {
  if (name == "independent") kind = SamplerKind::Independent;
  else if (name == "stratified") kind = SamplerKind::Stratified;
  else return false;
  return true;
}

const char* sampler_name(SamplerKind kind) {
  return kind == SamplerKind::Independent ? "independent" : "stratified";
}

void Sampler::start(int px, int py, int sample_index) {
  m_pixel_hash = hash_combine(hash_combine(hash_u32(m_seed), uint32_t(px)), uint32_t(py));
  m_sample = uint32_t(sample_index);
  m_dimension = 0;
}

float Sampler::get_1d() {
  const uint32_t dim = m_dimension++;
  const uint32_t pattern = hash_combine(m_pixel_hash, dim);
  if (m_kind == SamplerKind::Stratified) {
    // stratified in 1D: a permuted stratum plus jitter
    const uint32_t stratum = permute(m_sample, m_spp, pattern * 0x51633e2dU);
    return std::min((float(stratum) + rand_float(m_sample, pattern)) / float(m_spp), 0x1.fffffep-1f);
  }
  return unit_float(hash_combine(pattern, m_sample));
}

Vec2 Sampler::get_2d() {
  const uint32_t dim = m_dimension;
  m_dimension += 2;
  const uint32_t pattern = hash_combine(m_pixel_hash, dim);
  if (m_kind == SamplerKind::Stratified) return cmj_2d(m_sample, m_spp, pattern);
  return Vec2(unit_float(hash_combine(pattern, m_sample)), unit_float(hash_combine(pattern ^ 0x5bd1e995U, m_sample)));
}

}  // namespace lancer
