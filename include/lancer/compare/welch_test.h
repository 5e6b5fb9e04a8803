// Noise-aware comparison: Welch's t-test per pixel block and channel (Jung, Hanika & Dachsbacher,
// "Detecting Bias in Monte Carlo Renderers using Welch's t-test", JCGT 9(2), 2020).
#pragma once

#include "lancer/io/image_reader.h"

#include <string>
#include <vector>

namespace lancer {

struct NoiseAwareOptions {
  int block_size = 8;        // pixels per block side
  double alpha = 0.01;       // per-test significance
  double family_p = 1e-3;    // the image fails when this many rejections are less likely than this
  /// Block means closer than this fraction of the larger one are equal: float rounding, not bias
  /// (lancer's film and EXR files hold float32 sums; a zero- or tiny-variance block, such as a
  /// constant background, would otherwise reject a difference of a few ulps). 1e-5 is far below
  /// what any block resolves at practical sample counts (the cross-check's best is 2.5e-4).
  double rounding = 1e-5;
};

struct NoiseAwareResult {
  size_t tests = 0;          // blocks x channels
  size_t rejected = 0;
  size_t critical = 0;       // rejections at which the image fails (binomial tail <= family_p)
  double rejected_fraction = 0.0;
  bool passed = true;
};

/// Both images need the channels (e.g. R) and variance.<channel> (variance of each pixel's
/// mean), plus "lancer:spp" metadata; throws UsageError when they do not have them.
NoiseAwareResult noise_aware_compare(const Image& test, const Image& reference, const std::vector<std::string>& channels,
                                     const NoiseAwareOptions& options);

/// Two-sided p-value of Student's t with nu degrees of freedom.
double student_t_two_sided_p(double t, double nu);

/// Smallest k with P(X >= k) <= p for X ~ Binomial(n, alpha).
size_t binomial_critical_count(size_t n, double alpha, double p);

}  // namespace lancer
