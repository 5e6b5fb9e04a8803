// Threshold checks.
#include "lancer/compare/thresholds.h"

#include <fmt/format.h>

namespace lancer {

std::vector<std::string> threshold_violations(const CompareReport& report, const CompareThresholds& t) {
  std::vector<std::string> v;
  const ErrorFigures& f = report.overall;
  auto check = [&](const std::optional<double>& limit, double value, const char* name) {
    if (limit && !(value <= *limit)) v.push_back(fmt::format("{} {:.6g} > {:.6g}", name, value, *limit));
  };
  check(t.max_mae, f.mae, "MAE");
  check(t.max_rmse, f.rmse, "RMSE");
  check(t.max_relmse, f.relmse, "relMSE");
  check(t.max_error, f.max_error, "max error");
  check(t.fail_percent, f.over_percent, "pixels over threshold (%)");
  if (f.nonfinite_test > t.max_nonfinite) {
    v.push_back(fmt::format("{} NaN/Inf values in the test image (allowed {})", f.nonfinite_test, t.max_nonfinite));
  }
  return v;
}

}  // namespace lancer
