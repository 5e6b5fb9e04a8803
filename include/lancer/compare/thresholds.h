// Pass/fail limits for a comparison; each limit that is set and exceeded is one violation.
#pragma once

#include "lancer/compare/image_metrics.h"

#include <optional>
#include <string>
#include <vector>

namespace lancer {

struct CompareThresholds {
  std::optional<double> max_mae;
  std::optional<double> max_rmse;
  std::optional<double> max_relmse;
  std::optional<double> max_error;
  double fail_threshold = 0.05;         // per-value |a - b| that makes a pixel "over"
  std::optional<double> fail_percent;   // most pixels over fail_threshold, percent
  size_t max_nonfinite = 0;             // NaN/Inf values allowed in the test image
};

/// The limits the overall figures exceed, as sentences ("RMSE 0.012 > 0.01"); empty = pass.
std::vector<std::string> threshold_violations(const CompareReport& report, const CompareThresholds& t);

}  // namespace lancer
