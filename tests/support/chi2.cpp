// The direction-sampler chi-square test: histogram, expected counts, Pearson's test, integral,
// per-sample pdf and weight checks, and a readable report with the tables when it fails.
#include "support/chi2.h"

#include "support/chi_square.h"
#include "support/counter_rng.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>

namespace lancer::test {
namespace {

/// The minimum depth of the second look at a suspicious cell (see below): 4^5 rectangles, each
/// 1/32 of the cell on a side; a third look, at 4^7, when the second did not converge.
constexpr int deep_min_depth = 5;
constexpr int max_refined_cells = 24;

std::string format(const char* fmt, auto... args) {
  char text[1024];
  std::snprintf(text, sizeof text, fmt, args...);
  return text;
}

bool close(double a, double b, double tolerance) {
  return std::abs(a - b) <= tolerance * std::max(std::abs(a), std::abs(b)) + 1e-300;
}

/// Standardised residual of a cell: (observed - expected) / sqrt(expected).
double residual(double observed, double expected) { return (observed - expected) / std::sqrt(std::max(expected, 1.0)); }

/// One character per cell, rings as rows (from the axis), sectors as columns.
std::string residual_map(const SphericalGrid& grid, const std::vector<double>& observed, const std::vector<double>& expected) {
  std::string map = "residual map (rows: rings from the axis, columns: phi sectors; '.' |z| < 2, '+'/'-' 2-4, "
                    "'#'/'=' > 4 sigma, ' ' nothing expected or seen):\n";
  for (int ring = 0; ring < grid.rings(); ++ring) {
    map += format("  %7.3f deg |", 2.0 * std::asin(std::sqrt(0.5 * grid.ring_edge(ring + 1))) * 180.0 / M_PI);
    for (int sector = 0; sector < grid.sectors(); ++sector) {
      const size_t c = size_t(ring * grid.sectors() + sector);
      const double z = residual(observed[c], expected[c]);
      char ch = '.';
      if (expected[c] < 0.5 && observed[c] == 0.0) ch = ' ';
      else if (z >= 4.0) ch = '#';
      else if (z >= 2.0) ch = '+';
      else if (z <= -4.0) ch = '=';
      else if (z <= -2.0) ch = '-';
      map += ch;
    }
    map += "|\n";
  }
  return map;
}

std::string worst_cells(const SphericalGrid& grid, const std::vector<double>& observed, const std::vector<double>& expected) {
  std::vector<size_t> order(observed.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return std::abs(residual(observed[a], expected[a])) > std::abs(residual(observed[b], expected[b]));
  });
  std::string text = "largest residuals:\n";
  for (size_t k = 0; k < std::min<size_t>(12, order.size()); ++k) {
    const size_t c = order[k];
    const std::string where = c + 1 == observed.size() ? std::string("sampler failures") : grid.describe(int(c));
    text += format("  %-48s observed %10.0f expected %12.2f  z %+7.2f\n", where.c_str(), observed[c], expected[c],
                   residual(observed[c], expected[c]));
  }
  return text;
}

std::string write_tables(const SphericalGrid& grid, const Chi2Result& r, const std::string& name) {
  const char* dir = std::getenv("LANCER_CHI2_DIR");
  std::error_code ec;
  const std::filesystem::path folder = dir ? std::filesystem::path(dir) : std::filesystem::temp_directory_path(ec) / "lancer-chi2";
  std::filesystem::create_directories(folder, ec);
  std::string file = name;
  for (char& c : file)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '.') c = '_';
  const std::filesystem::path path = folder / (file + ".csv");
  std::ofstream out(path);
  if (!out) return "";
  out << "cell,ring,sector,description,observed,expected\n";
  for (int c = 0; c < grid.cells(); ++c)
    out << c << ',' << c / grid.sectors() << ',' << c % grid.sectors() << ",\"" << grid.describe(c) << "\","
        << r.observed[size_t(c)] << ',' << r.expected[size_t(c)] << '\n';
  out << grid.cells() << ",,,\"sampler failures\"," << r.observed.back() << ',' << r.expected.back() << '\n';
  return path.string();
}

std::string vec(const DVec3& w) { return format("(%.6f, %.6f, %.6f)", w.x, w.y, w.z); }

}  // namespace

uint32_t chi2_seed(std::string_view name) {
  for (std::string_view prefix : {std::string_view("DISABLED_")})
    if (name.find(prefix) != std::string_view::npos) name.remove_prefix(name.find(prefix) + prefix.size());
  uint64_t h = 1469598103934665603ULL;
  for (char c : name) h = (h ^ uint64_t(uint8_t(c))) * 1099511628211ULL;
  return uint32_t(h ^ (h >> 32));
}

Chi2Result chi2_direction_test(const SphericalGrid& grid, const DirectionSampler& sample, const DirectionFunction& density,
                               const Chi2Options& options) {
  Chi2Result r;
  // LANCER_CHI2_SCALE=k draws k times the samples (to look closer at a suspicious case)
  const char* scale = std::getenv("LANCER_CHI2_SCALE");
  const uint64_t samples = scale ? uint64_t(double(options.samples) * std::max(std::atof(scale), 1e-3)) : options.samples;
  const double n = double(samples);
  r.samples = samples;
  // LANCER_CHI2_SEED=s mixes s into every seed: the same tests on other samples (to check that a
  // pass is not luck of the seed; not the suite's setting)
  const char* reseed = std::getenv("LANCER_CHI2_SEED");
  const uint32_t seed = reseed ? options.seed ^ (0x9e3779b9u * uint32_t(std::strtoul(reseed, nullptr, 10))) : options.seed;
  r.observed.assign(size_t(grid.cells()) + 1, 0.0);
  double worst_pdf = 0.0, worst_weight = 0.0;

  // histogram, and the per-sample checks
  for (uint64_t i = 0; i < samples; ++i) {
    const std::array<float, 4> u = uniforms4(i, seed);
    const std::optional<DirectionSample> s = sample(Vec2(u[0], u[1]), u[2]);
    if (!s) {
      r.observed.back() += 1.0;
      continue;
    }
    ++r.accepted;
    const DVec3 wf = s->w;
    const double length = glm::length(wf);
    if (!std::isfinite(length) || std::abs(length - 1.0) > 1e-4 || !(s->pdf > 0.0) || !std::isfinite(s->pdf)) {
      if (r.invalid++ == 0) r.failures.push_back(format("invalid sample %llu: w %s, pdf %g", (unsigned long long)i, vec(wf).c_str(), s->pdf));
      continue;
    }
    const DVec3 w = wf / length;
    r.observed[size_t(grid.cell_of(w))] += 1.0;
    const double p = density(w);
    if (p == 0.0) {
      // the sample's direction misses the density's support: a bug, or (for a light) a direction
      // that grazes the edge and misses it in double precision after rounding to float
      if (r.edge_misses++ == 0) r.first_edge_miss = format("sample %llu: w %s, reported pdf %.8g, density 0", (unsigned long long)i, vec(w).c_str(), s->pdf);
      if (!s->point_pdf) continue;
    }
    const double reference = s->point_pdf ? *s->point_pdf : p;
    if (!close(s->pdf, reference, options.pdf_tolerance)) {
      ++r.pdf_mismatches;
      const double err = reference > 0.0 ? std::abs(s->pdf / reference - 1.0) : INFINITY;
      if (r.pdf_mismatches == 1 || err > worst_pdf) {
        worst_pdf = err;
        r.worst_pdf = format("sample %llu: w %s, reported pdf %.8g, density %.8g%s", (unsigned long long)i, vec(w).c_str(), s->pdf,
                             reference, s->point_pdf ? " (at the sample's point)" : "");
      }
    }
    if (s->weight && options.value && p > 0.0) {
      const double expected_weight = options.value(w) / s->pdf;
      if (!close(*s->weight, expected_weight, options.weight_tolerance)) {
        ++r.weight_mismatches;
        const double err = std::abs(*s->weight - expected_weight) / std::max(std::abs(expected_weight), 1e-300);
        if (r.weight_mismatches == 1 || err > worst_weight) {
          worst_weight = err;
          r.worst_weight = format("sample %llu: w %s, weight %.8g, value / pdf %.8g", (unsigned long long)i, vec(w).c_str(),
                                  *s->weight, expected_weight);
        }
      }
    }
  }

  // expected counts: the density over each cell, to a fraction of each cell's standard deviation
  // (the observed count is a second estimate of the cell's size: it only sets the accuracy)
  QuadratureOptions quadrature = options.quadrature;
  const double accuracy = options.quadrature_accuracy;
  quadrature.tolerance = [&](int cell, double estimate) {
    return accuracy * std::sqrt(std::max({n * estimate, r.observed[size_t(cell)], 1.0})) / n;
  };
  // cells no sample fell in get a coarser first look (min depth 1): a feature it misses there
  // changes nothing the test can see but the integral, and is looked at again when samples say so
  QuadratureOptions empty = quadrature;
  empty.min_depth = std::min(quadrature.min_depth, 1);
  std::vector<CellIntegral> cells;
  for (int c = 0; c < grid.cells(); ++c) cells.push_back(integrate_cell(grid, density, c, r.observed[size_t(c)] > 0.0 ? quadrature : empty));
  // cells with samples where the first pass found (almost) nothing, or far from what it found:
  // maybe a feature smaller than its 4^min_depth rectangles (a light's corner, the tip of a
  // grazing sliver) that both of its estimates missed alike; look again, finer, before believing
  // it (the worst max_refined_cells of them: more than that is no quadrature slip)
  auto z = [&](int c) { return std::abs(residual(r.observed[size_t(c)], n * cells[size_t(c)].value)); };
  auto suspicious = [&](int c) { return (n * cells[size_t(c)].value < 1.0 && r.observed[size_t(c)] > 0.0) || z(c) > 3.0; };
  std::vector<int> doubtful;
  for (int c = 0; c < grid.cells(); ++c)
    if (suspicious(c)) doubtful.push_back(c);
  std::sort(doubtful.begin(), doubtful.end(), [&](int a, int b) { return z(a) > z(b); });
  if (doubtful.size() > size_t(max_refined_cells)) doubtful.resize(size_t(max_refined_cells));
  for (int c : doubtful) {
    CellIntegral& cell = cells[size_t(c)];
    for (int depth = deep_min_depth; depth <= deep_min_depth + 2 && suspicious(c); depth += 2) {
      if (depth > deep_min_depth && cell.converged) break;  // a converged fine look is believed
      QuadratureOptions deeper = quadrature;
      deeper.min_depth = std::max(quadrature.min_depth, depth);
      deeper.max_depth = std::max(quadrature.max_depth, depth + 4);
      const uint64_t before = cell.evaluations;
      cell = integrate_cell(grid, density, c, deeper);
      cell.evaluations += before;
      ++r.refined_cells;
    }
  }
  r.expected.resize(r.observed.size());
  for (int c = 0; c < grid.cells(); ++c) {
    const CellIntegral& cell = cells[size_t(c)];
    r.expected[size_t(c)] = n * cell.value;
    r.integral += cell.value;
    r.integral_error += cell.error;
    r.evaluations += cell.evaluations;
    if (!cell.converged) ++r.unconverged_cells;
  }
  r.expected.back() = std::max(0.0, n * (1.0 - options.total_probability.value_or(r.integral)));

  // Pearson's test over the cells, and over the sampler's failures when their rate is known; when
  // it comes from the quadrature, a rare failure (1e-4) would be swamped by the integral's error,
  // so the failures are then checked apart, against that error too
  std::vector<double> observed = r.observed, expected = r.expected;
  if (!options.total_probability) {
    observed.pop_back(), expected.pop_back();
    const double margin = 4.0 * std::sqrt(std::max(r.expected.back(), 1.0)) + n * r.integral_error;
    if (std::abs(r.observed.back() - r.expected.back()) > margin)
      r.failures.push_back(format("the sampler failed %.0f times; the density's missing mass predicts %.1f (+- %.1f)", r.observed.back(),
                                  r.expected.back(), margin));
  }
  const PearsonResult pearson = pearson_test(observed, expected, options.min_expected);
  r.statistic = pearson.statistic;
  r.dof = pearson.dof;
  r.pooled_in = pearson.pooled_in;
  r.pooled_out = pearson.pooled_out;
  r.stray = pearson.stray;
  r.p_value = pearson.p_value;
  r.threshold = sidak_significance(options.significance, options.test_count);

  if (r.dof < 1) r.failures.push_back("no degrees of freedom: the grid is too coarse for this density (or nothing was sampled)");
  if (!(r.p_value >= r.threshold)) r.failures.push_back(format("chi-square rejects: p-value %.3g < %.3g", r.p_value, r.threshold));
  if (r.stray > options.max_stray_fraction * n)
    r.failures.push_back(format("%.0f samples in cells where the density integrates to 0", r.stray));
  if (options.total_probability && std::abs(r.integral - *options.total_probability) > options.integral_tolerance)
    r.failures.push_back(format("the density integrates to %.6f, not %.6f", r.integral, *options.total_probability));
  if (r.integral > 1.0 + options.integral_tolerance) r.failures.push_back(format("the density integrates to %.6f > 1", r.integral));
  if (double(r.edge_misses) > options.max_edge_miss_fraction * n)
    r.failures.push_back(format("%llu samples in directions where the density is 0 (first: %s)", (unsigned long long)r.edge_misses,
                                r.first_edge_miss.c_str()));
  const double allowed = options.max_mismatch_fraction * n;
  if (double(r.pdf_mismatches) > allowed)
    r.failures.push_back(format("%llu samples report a pdf that differs from the density by more than %g (worst: %s)",
                                (unsigned long long)r.pdf_mismatches, options.pdf_tolerance, r.worst_pdf.c_str()));
  if (double(r.weight_mismatches) > allowed)
    r.failures.push_back(format("%llu samples have weight != value / pdf (worst: %s)", (unsigned long long)r.weight_mismatches,
                                r.worst_weight.c_str()));

  r.summary = format("%s: chi2 %.1f, dof %d, p %.3g (threshold %.2g); %llu samples, %.4f accepted; integral %.6f; pooled %d -> %d; "
                     "pdf/weight mismatches %llu/%llu, edge misses %llu; quadrature %llu evaluations, %d cells refined%s",
                     options.name.c_str(), r.statistic, r.dof, r.p_value, r.threshold, (unsigned long long)r.samples,
                     double(r.accepted) / n, r.integral, r.pooled_in, r.pooled_out, (unsigned long long)r.pdf_mismatches,
                     (unsigned long long)r.weight_mismatches, (unsigned long long)r.edge_misses, (unsigned long long)r.evaluations,
                     r.refined_cells,
                     r.unconverged_cells ? format(", %d cells not converged", r.unconverged_cells).c_str() : "");
  r.report = r.summary + "\n";
  const char* dump = std::getenv("LANCER_CHI2_DUMP");
  if (!r.passed() || (dump && std::string(dump) == "1")) r.table_file = write_tables(grid, r, options.name);
  if (!r.passed()) {
    for (const std::string& f : r.failures) r.report += "  FAIL: " + f + "\n";
    r.report += worst_cells(grid, r.observed, r.expected);
    r.report += residual_map(grid, r.observed, r.expected);
    if (!r.table_file.empty()) r.report += "tables: " + r.table_file + "\n";
  }
  return r;
}

}  // namespace lancer::test
