// Summaries and convergence fits of bench measurements.
#include "app/bench/bench_results.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace lancer::app {

std::string Strategy::label() const {
  std::string s = sampler + " / " + light_sampling;
  if (threads > 0) s += fmt::format(" / {} thread{}", threads, threads == 1 ? "" : "s");
  if (wavefront) s += " / wavefront";
  return s;
}

Timing summarize(std::vector<double> samples) {
  std::sort(samples.begin(), samples.end());
  Timing t;
  const size_t n = samples.size();
  t.median = n % 2 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
  t.min = samples.front();
  t.max = samples.back();
  return t;
}

ConvergenceFit fit_convergence(const std::vector<const BenchRow*>& rows, double target) {
  ConvergenceFit fit;
  std::vector<std::pair<double, double>> pts;  // (log t, log relMSE)
  for (const BenchRow* r : rows)
    if (r->seconds.median > 0.0 && r->relmse > 0.0) pts.push_back({std::log(r->seconds.median), std::log(r->relmse)});
  if (pts.size() < 2) return fit;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& [x, y] : pts) sx += x, sy += y, sxx += x * x, sxy += x * y;
  const double n = double(pts.size()), den = n * sxx - sx * sx;
  if (den <= 0.0) return fit;
  fit.slope = (n * sxy - sx * sy) / den;
  fit.log_a = (sy - fit.slope * sx) / n;
  fit.valid = true;
  const double lt = std::log(target);
  std::sort(pts.begin(), pts.end());
  // the first measured segment (in time order) that crosses the target
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const auto [x0, y0] = pts[i];
    const auto [x1, y1] = pts[i + 1];
    if ((y0 - lt) * (y1 - lt) <= 0.0 && y0 != y1) {
      fit.time_to_target = std::exp(x0 + (lt - y0) * (x1 - x0) / (y1 - y0));
      return fit;
    }
  }
  if (pts.front().second <= lt) {  // the fastest run is already below the target
    fit.time_to_target = std::exp(pts.front().first);
    fit.upper_bound = true;
    return fit;
  }
  fit.extrapolated = true;
  fit.time_to_target = fit.slope < 0.0 ? std::exp((lt - fit.log_a) / fit.slope) : 0.0;
  return fit;
}

}  // namespace lancer::app
