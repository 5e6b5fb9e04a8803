// Chi-square statistics: incomplete gamma by its power series and its continued fraction
// (the split of Numerical Recipes 6.2: series below x = a + 1, Lentz's continued fraction above).
#include "support/chi_square.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace lancer::test {
namespace {

constexpr double epsilon = 1e-15;
constexpr int max_iterations = 1000000;

/// log of the common prefactor x^a e^-x / Gamma(a)
double log_prefactor(double a, double x) { return a * std::log(x) - x - std::lgamma(a); }

/// P(a, x) by the series x^a e^-x / Gamma(a + 1) * sum_n x^n / ((a + 1) ... (a + n)), for x < a + 1.
double gamma_p_series(double a, double x) {
  double term = 1.0 / a, sum = term;
  for (int n = 1; n < max_iterations; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * epsilon) break;
  }
  return sum * std::exp(log_prefactor(a, x));
}

/// Q(a, x) by the continued fraction 1 / (x + 1 - a - 1 (1 - a) / (x + 3 - a - ...)), for x >= a + 1.
double gamma_q_fraction(double a, double x) {
  constexpr double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < max_iterations; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < epsilon) break;
  }
  return std::exp(log_prefactor(a, x)) * h;
}

}  // namespace

double regularized_gamma_p(double a, double x) {
  if (!(a > 0.0) || !(x >= 0.0)) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0) return 0.0;
  if (std::isinf(x)) return 1.0;
  return x < a + 1.0 ? gamma_p_series(a, x) : 1.0 - gamma_q_fraction(a, x);
}

double regularized_gamma_q(double a, double x) {
  if (!(a > 0.0) || !(x >= 0.0)) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0) return 1.0;
  if (std::isinf(x)) return 0.0;
  return x < a + 1.0 ? 1.0 - gamma_p_series(a, x) : gamma_q_fraction(a, x);
}

double chi_square_survival(double x, double dof) {
  if (!(dof > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return x <= 0.0 ? 1.0 : regularized_gamma_q(0.5 * dof, 0.5 * x);
}

double sidak_significance(double alpha, int tests) {
  // -expm1(log1p(-alpha) / n): no cancellation for small alpha / large n
  return -std::expm1(std::log1p(-alpha) / double(std::max(tests, 1)));
}

PearsonResult pearson_test(const std::vector<double>& observed, const std::vector<double>& expected, double min_expected) {
  PearsonResult r;
  std::vector<size_t> order(expected.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return expected[a] < expected[b]; });
  double pool_observed = 0.0, pool_expected = 0.0;
  int pool_size = 0, categories = 0;
  auto add = [&](double o, double e) {
    r.statistic += (o - e) * (o - e) / e;
    ++categories;
  };
  for (size_t i : order) {
    const double o = observed[i], e = expected[i];
    if (e <= 0.0) {
      r.stray += o;  // the caller decides how many it tolerates (rounding at a density's edge)
      continue;
    }
    if (e < min_expected || (pool_size > 0 && pool_expected < min_expected)) {
      pool_observed += o;
      pool_expected += std::max(e, 0.0);
      ++pool_size;
    } else {
      add(o, e);
    }
  }
  if (pool_size > 0) {
    r.pooled_in = pool_size;
    add(pool_observed, pool_expected);
    r.pooled_out = 1;
  }
  r.dof = categories - 1;
  r.p_value = r.dof >= 1 ? chi_square_survival(r.statistic, r.dof) : 1.0;
  return r;
}

}  // namespace lancer::test
