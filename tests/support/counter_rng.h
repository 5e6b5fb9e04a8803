// Philox4x32-10 (Salmon et al., "Parallel Random Numbers: As Easy as 1, 2, 3", SC 2011): a
// counter-based generator, so the uniforms of sample i are a pure function of (seed, i) and a
// statistical test draws the same numbers on every machine, in any order, on any thread.
#pragma once

#include <array>
#include <cstdint>

namespace lancer::test {

/// The 10-round Philox4x32 bijection of a 128-bit counter under a 64-bit key.
constexpr std::array<uint32_t, 4> philox4x32_10(std::array<uint32_t, 4> c, std::array<uint32_t, 2> k) {
  constexpr uint32_t m0 = 0xD2511F53u, m1 = 0xCD9E8D57u, w0 = 0x9E3779B9u, w1 = 0xBB67AE85u;
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      k[0] += w0;
      k[1] += w1;
    }
    const uint64_t p0 = uint64_t(m0) * c[0], p1 = uint64_t(m1) * c[2];
    c = {uint32_t(p1 >> 32) ^ c[1] ^ k[0], uint32_t(p1), uint32_t(p0 >> 32) ^ c[3] ^ k[1], uint32_t(p0)};
  }
  return c;
}

/// Four uniforms in [0, 1) (24 bits each, exactly representable as float) for sample `index` of
/// stream `seed`.
inline std::array<float, 4> uniforms4(uint64_t index, uint32_t seed) {
  const std::array<uint32_t, 4> r =
      philox4x32_10({uint32_t(index), uint32_t(index >> 32), 0x6c616e63u /* "lanc" */, 0u}, {seed, 0x63686932u /* "chi2" */});
  return {float(r[0] >> 8) * 0x1p-24f, float(r[1] >> 8) * 0x1p-24f, float(r[2] >> 8) * 0x1p-24f, float(r[3] >> 8) * 0x1p-24f};
}

}  // namespace lancer::test
