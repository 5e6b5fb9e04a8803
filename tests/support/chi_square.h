// Pearson's chi-square goodness-of-fit test: the regularised incomplete gamma function, the
// chi-square tail probability, pooling of sparse categories and the Sidak-corrected threshold.
#pragma once

#include <vector>

namespace lancer::test {

/// P(a, x) = gamma(a, x) / Gamma(a), the regularised lower incomplete gamma function (a > 0, x >= 0).
double regularized_gamma_p(double a, double x);
/// Q(a, x) = 1 - P(a, x), computed directly so that it stays accurate far into the tail.
double regularized_gamma_q(double a, double x);
/// P(X >= x) for X chi-square distributed with `dof` degrees of freedom: a test's p-value.
double chi_square_survival(double x, double dof);
/// The per-test significance that gives `tests` independent tests together the significance
/// alpha (Sidak): 1 - (1 - alpha)^(1 / tests).
double sidak_significance(double alpha, int tests);

struct PearsonResult {
  double statistic = 0.0;
  int dof = 0;                        // categories after pooling, minus one
  int pooled_in = 0, pooled_out = 0;  // sparse categories pooled, and the categories they became
  double stray = 0.0;                 // observations in categories of expected count 0
  double p_value = 1.0;
};

/// Pearson's statistic of observed against expected counts (equal totals, all parameters known).
/// Categories are taken in increasing order of expected count; those below min_expected, and
/// the following ones until the pool reaches min_expected, are pooled into one category (the
/// rule of pbrt-v4's and Mitsuba 3's chi2 tests). Categories of expected count 0 are left out;
/// their observations are counted in `stray` for the caller to judge.
PearsonResult pearson_test(const std::vector<double>& observed, const std::vector<double>& expected, double min_expected = 5.0);

}  // namespace lancer::test
