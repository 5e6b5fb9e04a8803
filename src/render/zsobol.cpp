// ZSobol sample indices: Morton order of the pixels, with hashed base-4 digit permutations.
#include "lancer/render/zsobol.h"

#include <array>
#include <cstddef>

namespace lancer {
namespace {

/// The 24 permutations of {0, 1, 2, 3}, in lexicographic order.
constexpr std::array<std::array<uint8_t, 4>, 24> make_permutations() {
  std::array<std::array<uint8_t, 4>, 24> p{};
  int n = 0;
  for (uint8_t a = 0; a < 4; ++a)
    for (uint8_t b = 0; b < 4; ++b)
      for (uint8_t c = 0; c < 4; ++c)
        for (uint8_t d = 0; d < 4; ++d)
          if (a != b && a != c && a != d && b != c && b != d && c != d) p[std::size_t(n++)] = {a, b, c, d};
  return p;
}
constexpr auto permutations = make_permutations();

/// splitmix64's finaliser.
constexpr uint64_t mix_64(uint64_t x) {
  x ^= x >> 31;
  x *= 0x7fb5d329728ea185ULL;
  x ^= x >> 27;
  x *= 0x81dadef4bc2dd44dULL;
  x ^= x >> 33;
  return x;
}

uint32_t spread_bits(uint32_t x) {
  x &= 0xffffU;
  x = (x | (x << 8)) & 0x00ff00ffU;
  x = (x | (x << 4)) & 0x0f0f0f0fU;
  x = (x | (x << 2)) & 0x33333333U;
  x = (x | (x << 1)) & 0x55555555U;
  return x;
}

}  // namespace

uint32_t morton_2d(uint32_t x, uint32_t y) { return spread_bits(x) | (spread_bits(y) << 1); }

uint32_t zsobol_index(uint32_t morton, uint32_t sample, uint32_t log2_n, uint32_t dimension_key) {
  const uint64_t index = (uint64_t(morton) << log2_n) | sample;
  const uint64_t key = 0x5555555555555555ULL * (uint64_t(dimension_key) + 1);
  // digits are aligned on the pixel boundary: with an odd log2_n the lowest bit is a digit of its own
  const bool odd = (log2_n & 1U) != 0;
  const int lowest = odd ? 1 : 0;
  uint64_t out = 0;
  int shift = odd ? 31 : 30;
  // the digits above the index's highest non-zero one are 0 with only 0s above them: all take
  // the same permuted value (one hash instead of one per digit; same bits as the loop below)
  const uint32_t zero_digit = permutations[uint32_t((mix_64(key) >> 40) % 24)][0];
  for (; shift >= lowest && (index >> shift) == 0; shift -= 2) out |= uint64_t(zero_digit) << shift;
  for (; shift >= lowest; shift -= 2) {
    const uint32_t digit = uint32_t(index >> shift) & 3U;
    const uint64_t higher = index >> (shift + 2);
    const uint32_t p = uint32_t((mix_64(higher ^ key) >> 40) % 24);
    out |= uint64_t(permutations[p][digit]) << shift;
  }
  if (odd) out |= (index & 1U) ^ (mix_64((index >> 1) ^ key) & 1U);
  return uint32_t(out);
}

}  // namespace lancer
