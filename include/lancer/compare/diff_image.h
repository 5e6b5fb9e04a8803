// Difference images for a person to look at: false colour of the per-pixel error, plus the raw
// signed differences as EXR.
#pragma once

#include "lancer/core/image.h"

#include <string>
#include <vector>

namespace lancer {

/// Per pixel max over channels of |test - reference| / scale through a black-blue-green-
/// yellow-red-white ramp (1 = red); NaN/Inf pixels are magenta.
Image false_colour_error(const Image& test, const Image& reference, double scale);

/// test - reference per channel (both already holding the same channels in the same order).
Image signed_difference(const Image& test, const Image& reference);

/// Writes OUT (false colour; .png/.jpg, or .exr) and, beside it, <stem>.exr with the signed
/// differences (<stem>-raw.exr when OUT itself is an EXR). Returns the paths written.
std::vector<std::string> write_diff_images(const std::string& out, const Image& test, const Image& reference, double scale);

}  // namespace lancer
