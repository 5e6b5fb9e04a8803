// Welch's t-test on per-block means with the variance-of-the-mean channels of both images.
#include "lancer/compare/welch_test.h"

#include "lancer/core/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace lancer {
namespace {

// continued fraction of the incomplete beta function (modified Lentz)
double beta_continued_fraction(double a, double b, double x) {
  const double tiny = 1e-300;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0, d = 1.0 - qab * x / qap;
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const int m2 = 2 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < 1e-14) break;
  }
  return h;
}

double incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(a, b, x) / a;
  return 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

int index_of(const Image& img, const std::string& name, const char* which) {
  const auto it = std::find(img.channels.begin(), img.channels.end(), name);
  if (it == img.channels.end()) {
    throw UsageError(fmt::format("--noise-aware: the {} image has no channel \"{}\" (render it with --variance)", which, name));
  }
  return int(it - img.channels.begin());
}

double spp_of(const Image& img, const char* which) {
  const auto it = img.metadata.find("lancer:spp");
  if (it == img.metadata.end()) throw UsageError(fmt::format("--noise-aware: the {} image has no lancer:spp metadata", which));
  const double spp = std::atof(it->second.c_str());
  if (!(spp >= 2.0)) throw UsageError(fmt::format("--noise-aware: the {} image needs at least 2 spp", which));
  return spp;
}

}  // namespace

double student_t_two_sided_p(double t, double nu) {
  if (!std::isfinite(t)) return 0.0;
  return incomplete_beta(0.5 * nu, 0.5, nu / (nu + t * t));
}

size_t binomial_critical_count(size_t n, double alpha, double p) {
  // walk the upper tail from k = n down, in log space
  std::vector<double> log_pmf(n + 1);
  for (size_t k = 0; k <= n; ++k) {
    log_pmf[k] = std::lgamma(double(n) + 1) - std::lgamma(double(k) + 1) - std::lgamma(double(n - k) + 1) +
                 double(k) * std::log(alpha) + double(n - k) * std::log1p(-alpha);
  }
  double tail = 0.0;
  for (size_t k = n + 1; k-- > 0;) {
    tail += std::exp(log_pmf[k]);
    if (tail > p) return k + 1;
  }
  return 0;
}

NoiseAwareResult noise_aware_compare(const Image& test, const Image& ref, const std::vector<std::string>& channels,
                                     const NoiseAwareOptions& options) {
  if (test.width != ref.width || test.height != ref.height) throw UsageError("--noise-aware: the images have different sizes");
  const double n1 = spp_of(test, "test"), n2 = spp_of(ref, "reference");
  const int bs = std::max(1, options.block_size);
  NoiseAwareResult r;
  for (const std::string& ch : channels) {
    const int ta = index_of(test, ch, "test"), tv = index_of(test, "variance." + ch, "test");
    const int ra = index_of(ref, ch, "reference"), rv = index_of(ref, "variance." + ch, "reference");
    for (int by = 0; by < test.height; by += bs) {
      for (int bx = 0; bx < test.width; bx += bs) {
        double m1 = 0, m2 = 0, v1 = 0, v2 = 0;
        int count = 0;
        for (int y = by; y < std::min(by + bs, test.height); ++y) {
          for (int x = bx; x < std::min(bx + bs, test.width); ++x) {
            m1 += test.at(x, y, ta);
            v1 += test.at(x, y, tv);
            m2 += ref.at(x, y, ra);
            v2 += ref.at(x, y, rv);
            ++count;
          }
        }
        if (!std::isfinite(m1 + m2 + v1 + v2)) continue;
        m1 /= count;
        m2 /= count;
        v1 /= double(count) * count;  // variance of the block mean: pixels are independent
        v2 /= double(count) * count;
        ++r.tests;
        bool reject;
        if (std::abs(m1 - m2) <= options.rounding * std::max(std::abs(m1), std::abs(m2))) {
          reject = false;  // equal to float rounding
        } else if (v1 + v2 <= 0.0) {
          reject = true;
        } else {
          const double t = (m1 - m2) / std::sqrt(v1 + v2);
          const double nu1 = count * (n1 - 1.0), nu2 = count * (n2 - 1.0);
          const double nu = (v1 + v2) * (v1 + v2) / (v1 * v1 / nu1 + v2 * v2 / nu2);
          reject = student_t_two_sided_p(t, nu) < options.alpha;
        }
        if (reject) ++r.rejected;
      }
    }
  }
  r.critical = binomial_critical_count(r.tests, options.alpha, options.family_p);
  r.rejected_fraction = r.tests ? double(r.rejected) / double(r.tests) : 0.0;
  r.passed = r.rejected < r.critical;
  return r;
}

}  // namespace lancer
