// The sample index of pbrt-v4's ZSobol sampler (Ahmed & Wonka, "Screen-Space Blue-Noise Diffusion
// of Monte Carlo Sampling Error via Hierarchical Ordering of Pixels", SIGGRAPH Asia 2020).
#pragma once

#include <cstdint>

namespace lancer {

/// Interleaves the low 16 bits of x (even bits) and y (odd bits): the pixel's Z-order index.
uint32_t morton_2d(uint32_t x, uint32_t y);

/// The Sobol index of sample `sample` (< 2^log2_n) of the pixel with Morton index `morton`, for
/// one dimension: the index (morton << log2_n) | sample with every base-4 digit permuted by a
/// hash of the digits above it and of `dimension_key`. Per pixel, its 2^log2_n samples are one
/// aligned block of the Sobol sequence (a (0, log2_n, 2)-net in Sobol dimensions 0 and 1); the
/// 4^j pixels of an aligned 2^j x 2^j Morton block together are one aligned block too, which is
/// what spreads the error as blue noise. Only the low 32 bits are kept (what the 32-bit Sobol
/// generator reads).
uint32_t zsobol_index(uint32_t morton, uint32_t sample, uint32_t log2_n, uint32_t dimension_key);

}  // namespace lancer
