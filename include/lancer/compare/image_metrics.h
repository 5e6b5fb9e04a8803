// Error figures between a test image and a reference: MAE, RMSE, relMSE, PSNR, max error,
// pixels over a threshold, NaN/Inf counts, per channel and overall.
#pragma once

#include "lancer/io/image_reader.h"

#include <string>
#include <vector>

namespace lancer {

struct ErrorFigures {
  std::string channel;       // channel name, or "all"
  double mae = 0.0;          // mean |a - b|
  double rmse = 0.0;         // sqrt(mean (a - b)^2)
  double relmse = 0.0;       // mean (a - b)^2 / (b^2 + 0.01)
  double psnr = 0.0;         // 20 log10(1 / rmse), peak 1 (inf when identical)
  double max_error = 0.0;    // max |a - b|
  int max_x = 0, max_y = 0;  // where it is
  std::string max_channel;
  size_t over_threshold = 0;  // pixels with |a - b| > fail_threshold in any compared channel
  double over_percent = 0.0;
  size_t nonfinite_test = 0;  // NaN or Inf values
  size_t nonfinite_reference = 0;
};

struct CompareReport {
  int width = 0;
  int height = 0;
  double fail_threshold = 0.0;
  std::vector<ErrorFigures> channels;
  ErrorFigures overall;
};

/// The channels compared by default: those of the primary layer (names without a '.'), which
/// must be the same set in both images. `requested` (if non-empty) selects channels by name.
std::vector<std::string> channels_to_compare(const Image& test, const Image& reference,
                                             const std::vector<std::string>& requested);

/// Compares test against reference over the named channels; throws UsageError when the sizes
/// differ or a channel is missing. Non-finite values count as non-finite and as 0 in the figures.
CompareReport compare_images(const Image& test, const Image& reference, const std::vector<std::string>& channels,
                             double fail_threshold);

/// The image with only the named channels, in that order.
Image select_channels(const Image& image, const std::vector<std::string>& channels);

}  // namespace lancer
