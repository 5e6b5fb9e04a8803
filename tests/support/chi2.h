// The statistical test of a direction sampler against its density (after Mitsuba 3's chi2.py
// and pbrt-v4's bsdfs_test.cpp): a histogram of sampled directions on a spherical grid against
// the density integrated over the same cells, Pearson's test with a Sidak-corrected threshold,
// the density's integral over the sphere, and per-sample checks of the reported pdf and weight.
#pragma once

#include "lancer/core/math.h"
#include "support/spherical_grid.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lancer::test {

/// An upper bound on the number of chi-square tests in lancer_tests: the Sidak correction makes
/// the whole suite, not each test, reject a correct sampler with probability `significance`.
/// Raise it when the suite grows past it (`grep -c chi2_direction_test` over tests/ counts the
/// call sites; a call in a loop counts once per iteration).
constexpr int chi2_suite_tests = 200;

/// One sampled direction: unit w, the density the sampler reports for it (solid angle), and, when
/// the sampler has one, its weight value / pdf (f cos / pdf for a BSDF, L / pdf for a light).
struct DirectionSample {
  DVec3 w{0.0};
  double pdf = 0.0;
  std::optional<double> weight;
  /// The density at this sample as the pdf function gives it from the sample's own data (a light:
  /// emitter_pdf at the sampled point) when the direction alone is ill-conditioned (near a
  /// sphere's silhouette the pdf goes as 1 / cos, and a rounded direction meets the sphere
  /// elsewhere); the reported pdf is then checked against this, not against density(w).
  std::optional<double> point_pdf;

  DirectionSample(const Vec3& w_, double pdf_, std::optional<double> weight_ = std::nullopt) : w(w_), pdf(pdf_), weight(weight_) {}
  DirectionSample(const DVec3& w_, double pdf_, std::optional<double> weight_ = std::nullopt) : w(w_), pdf(pdf_), weight(weight_) {}
};

/// Maps uniforms (u in [0,1)^2, u1 in [0,1)) to a sample, or to nothing (the sampler fails).
using DirectionSampler = std::function<std::optional<DirectionSample>(const Vec2& u, float u1)>;
/// A function of a unit direction: the density being tested, or the value for the weight check.
using DirectionFunction = std::function<double(const DVec3& w)>;

struct Chi2Options {
  std::string name = "chi2";   // in the report and the name of the table file
  uint64_t samples = 200000;
  uint32_t seed = 1;
  double significance = 0.01;  // for the whole suite; each test uses the Sidak-corrected level
  int test_count = chi2_suite_tests;
  double min_expected = 5.0;   // cells below this expected count are pooled
  /// The density's integral over the sphere when it is known (1 for a sampler that never fails,
  /// the fraction of successes otherwise): the chi-square test then counts the sampler's failures
  /// as one more category, expecting N (1 - total_probability). Unset, the failures are checked
  /// apart against N (1 - the integral), within 4 sigma plus the quadrature's error estimate.
  std::optional<double> total_probability;
  double integral_tolerance = 2e-3;
  double pdf_tolerance = 1e-3;            // relative: reported pdf against density(w)
  double weight_tolerance = 1e-3;         // relative: weight against value(w) / density(w)
  double max_mismatch_fraction = 0.0;     // of samples allowed to fail either check
  /// of samples allowed in directions where the density is 0: 0 for BSDFs; lights allow the few
  /// directions that graze the light's edge and miss it once rounded to float (~perimeter x 1e-7 / size)
  double max_edge_miss_fraction = 0.0;
  double max_stray_fraction = 1e-5;       // samples in cells of expected count 0 (pbrt-v4's leniency)
  /// Quadrature error allowed per cell, in standard deviations of the cell's count.
  double quadrature_accuracy = 0.2;
  QuadratureOptions quadrature;           // depths (its tolerance is set from quadrature_accuracy)
  DirectionFunction value;                // when set: f cos or L at w, for the weight check
};

struct Chi2Result {
  double statistic = 0.0, p_value = 1.0, threshold = 0.0;
  int dof = 0, pooled_in = 0, pooled_out = 0;
  uint64_t samples = 0, accepted = 0;  // drawn, and returned by the sampler
  double stray = 0.0;
  double integral = 0.0, integral_error = 0.0;  // of the density over the sphere (quadrature)
  int unconverged_cells = 0;
  uint64_t evaluations = 0;
  uint64_t invalid = 0;  // not unit, not finite, or pdf <= 0
  uint64_t pdf_mismatches = 0, weight_mismatches = 0;
  uint64_t edge_misses = 0;             // samples where the density is 0 (not in pdf_mismatches)
  int refined_cells = 0;                // cells integrated a second time, finer (see chi2.cpp)
  std::string worst_pdf, worst_weight, first_edge_miss;  // the worst mismatch of each kind, as text
  std::vector<double> observed, expected;  // per cell, then one more: the sampler's failures
  std::vector<std::string> failures;       // why the test fails; empty when it passes
  std::string summary;                     // one line
  std::string report;                      // summary, failures and, on failure, the tables
  std::string table_file;                  // where the tables were written (on failure)

  bool passed() const { return failures.empty(); }
};

/// A seed from a test's name, the same whether or not the name carries gtest's DISABLED_ prefix
/// (so that enabling a test does not change its samples); FNV-1a, the same on every platform.
uint32_t chi2_seed(std::string_view name);

/// Draws options.samples samples with the counter-based uniforms of options.seed, bins them on
/// `grid`, integrates `density` over its cells and runs every check. On failure the observed and
/// expected tables go to $LANCER_CHI2_DIR (default: the system temp folder)/<name>.csv and a map
/// of standardised residuals is in the report; LANCER_CHI2_DUMP=1 writes the tables always, and
/// LANCER_CHI2_SCALE=k draws k times options.samples and LANCER_CHI2_SEED=s mixes s into the
/// seed (for a closer look, or to check that a pass is not the seed's luck; not the suite's setting).
Chi2Result chi2_direction_test(const SphericalGrid& grid, const DirectionSampler& sample, const DirectionFunction& density,
                               const Chi2Options& options);

}  // namespace lancer::test
