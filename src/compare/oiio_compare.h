// Private to src/compare: the figures of OpenImageIO 2.4's ImageBufAlgo::compare, computed the
// same way (same order of sums, same float/double roundings), so `lancer compare` prints the
// same numbers without loading OpenImageIO. Checked bit for bit against it in tests/oiio/.
#pragma once

#include "lancer/core/image.h"

#include <cstddef>
#include <vector>

namespace lancer {

struct CompareResults {
  double meanerror = 0.0, rms_error = 0.0, maxerror = 0.0;
  int maxx = 0, maxy = 0, maxc = 0;
  size_t nfail = 0;    // pixels with an error > failthresh in a compared channel
  double relsum = 0.0;  // sum of (a - b)^2 / (b^2 + 0.01) in double, in the same order (lancer's relMSE)
};

/// Compares two images of the same size and channels holding finite values, as
/// ImageBufAlgo::compare(a, b, failthresh, failthresh, roi) does with relative thresholds 0:
/// element c for the ROI of channel c alone, the last element for all channels, in one pass.
std::vector<CompareResults> compare_like_oiio(const Image& a, const Image& b, float failthresh);

}  // namespace lancer
