// The statistics under the chi-square harness, against values lancer did not compute: printed
// chi-square tables, closed forms of the incomplete gamma function, mpmath, Random123's
// known-answer vectors.
#include "support/chi_square.h"
#include "support/counter_rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lancer::test {
namespace {

TEST(ChiSquare, SurvivalMatchesPrintedTables) {
  // upper-tail critical values (Abramowitz & Stegun table 26.8; NIST/SEMATECH handbook 1.3.6.7.4)
  struct Row {
    double dof, x, p;
  };
  for (const Row& row : {Row{1, 3.841459, 0.05}, Row{1, 6.634897, 0.01}, Row{2, 5.991465, 0.05}, Row{3, 0.351846, 0.95},
                         Row{10, 18.307038, 0.05}, Row{10, 23.209251, 0.01}, Row{30, 50.892181, 0.01}, Row{100, 124.342113, 0.05},
                         Row{100, 135.806723, 0.01}, Row{100, 149.449252, 0.001}})
    EXPECT_NEAR(chi_square_survival(row.x, row.dof), row.p, 1e-6 * std::max(1.0, row.p * 10)) << row.dof << " " << row.x;
}

TEST(ChiSquare, IncompleteGammaMatchesClosedForms) {
  for (double x : {1e-6, 0.01, 0.3, 1.0, 2.5, 7.0, 30.0, 200.0}) {
    // a = 1: P = 1 - e^-x; a = 1/2: Q = erfc(sqrt x)
    EXPECT_NEAR(regularized_gamma_p(1.0, x), -std::expm1(-x), 1e-14) << x;
    EXPECT_NEAR(regularized_gamma_q(0.5, x) / std::erfc(std::sqrt(x)), 1.0, 1e-11) << x;
    // integer a: Q(n, x) = e^-x sum_{k<n} x^k / k! (the Poisson tail), for n up to 300
    for (int a : {2, 5, 17, 60, 300}) {
      long double term = std::exp(-(long double)x), sum = 0.0L;
      for (int k = 0; k < a; ++k) {
        sum += term;
        term *= (long double)x / (k + 1);
      }
      const double q = regularized_gamma_q(a, x);
      if (sum > 1e-300L) {
        EXPECT_NEAR(q / double(sum), 1.0, 1e-10) << "a " << a << " x " << x;
      }
      EXPECT_NEAR(regularized_gamma_p(a, x) + q, 1.0, 1e-13);
    }
  }
  // dof = 2: the survival function is e^(-x/2)
  for (double x : {0.1, 1.0, 10.0, 100.0}) EXPECT_NEAR(chi_square_survival(x, 2.0) / std::exp(-0.5 * x), 1.0, 1e-12);
}

TEST(ChiSquare, IncompleteGammaMatchesMpmath) {
  // mpmath.gammainc(a, x, inf, regularized=True) at 30 digits
  struct Row {
    double a, x, q;
  };
  for (const Row& row : {Row{2.5, 1.0, 0.84914503608460964}, Row{7.5, 3.0, 0.97974774671781337},
                         Row{150, 150, 0.48914177025064032}, Row{150, 120, 0.99543655869584876},
                         Row{150, 300, 3.2908366136171747e-22}, Row{300.5, 280.0, 0.88322350100254052},
                         Row{1000, 1100, 0.0010593232539299773}, Row{0.001, 0.5, 0.00056006665647074989},
                         Row{0.5, 20, 2.539628589470865e-10}})
    EXPECT_NEAR(regularized_gamma_q(row.a, row.x) / row.q, 1.0, 1e-9) << row.a << " " << row.x;
  EXPECT_NEAR(regularized_gamma_p(3, 0.001) / 1.6654171665278076e-10, 1.0, 1e-9);
  EXPECT_NEAR(regularized_gamma_p(42, 10) / 4.2019673344493777e-14, 1.0, 1e-9);
}

TEST(ChiSquare, SidakCorrection) {
  EXPECT_NEAR(sidak_significance(0.01, 1), 0.01, 1e-15);
  // 1 - 0.99^(1/200)
  EXPECT_NEAR(sidak_significance(0.01, 200), 5.02508e-5, 1e-9);
  // n tests at the corrected level together reject with probability alpha
  EXPECT_NEAR(1.0 - std::pow(1.0 - sidak_significance(0.05, 37), 37), 0.05, 1e-12);
}

TEST(ChiSquare, PearsonPoolsSparseCellsInOrderOfExpectation) {
  // cells with expected 1, 2, 3 (pool: 6, observed 2 + 1 + 5 = 8), then 10 and 20
  const PearsonResult r = pearson_test({5, 1, 2, 12, 17}, {3, 2, 1, 10, 20}, 5.0);
  EXPECT_EQ(r.pooled_in, 3);
  EXPECT_EQ(r.pooled_out, 1);
  EXPECT_EQ(r.dof, 2);
  EXPECT_NEAR(r.statistic, 4.0 / 6 + 4.0 / 10 + 9.0 / 20, 1e-12);
  EXPECT_NEAR(r.p_value, std::exp(-0.5 * r.statistic), 1e-12);
  // observations where nothing is expected are stray, left for the caller to judge
  const PearsonResult s = pearson_test({3, 50, 40}, {0, 50, 50}, 5.0);
  EXPECT_EQ(s.stray, 3.0);
  EXPECT_EQ(s.dof, 1);
  EXPECT_NEAR(s.statistic, 2.0, 1e-12);
}

TEST(CounterRng, PhiloxMatchesRandom123KnownAnswers) {
  // Random123 kat_vectors, "philox4x32 10" lines: counter, key, expected output
  using A4 = std::array<uint32_t, 4>;
  EXPECT_EQ(philox4x32_10({0, 0, 0, 0}, {0, 0}), (A4{0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}));
  EXPECT_EQ(philox4x32_10({~0u, ~0u, ~0u, ~0u}, {~0u, ~0u}), (A4{0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}));
  EXPECT_EQ(philox4x32_10({0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344}, {0xa4093822, 0x299f31d0}),
            (A4{0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}));
}

TEST(CounterRng, UniformsAreInTheUnitIntervalWithTheRightMean) {
  double sum = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i)
    for (float u : uniforms4(uint64_t(i), 7)) {
      ASSERT_GE(u, 0.0f);
      ASSERT_LT(u, 1.0f);
      sum += u;
    }
  // mean of 4n uniforms: 1/2 within 5 standard deviations (sqrt(1/12 / 4n) = 7.2e-4)
  EXPECT_NEAR(sum / (4.0 * n), 0.5, 5 * 7.3e-4);
}

}  // namespace
}  // namespace lancer::test
