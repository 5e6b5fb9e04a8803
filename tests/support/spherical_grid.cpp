// Spherical (1 - cos theta, phi) grids and adaptive Simpson cubature over their cells.
#include "support/spherical_grid.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

namespace lancer::test {
namespace {

constexpr double two_pi = 6.283185307179586476925;

/// An orthonormal basis (x, y) around unit z (Duff et al. 2017), in double.
void basis(const DVec3& z, DVec3& x, DVec3& y) {
  const double sign = std::copysign(1.0, z.z);
  const double a = -1.0 / (sign + z.z), b = z.x * z.y * a;
  x = DVec3(1.0 + sign * z.x * z.x * a, sign * b, -sign * z.x);
  y = DVec3(b, sign + z.y * z.y * a, -z.y);
}

std::vector<double> uniform_edges(double lo, double hi, int n) {
  std::vector<double> e;
  for (int i = 0; i <= n; ++i) e.push_back(lo + (hi - lo) * i / n);
  return e;
}

/// Adaptive Simpson over one rectangle [u0, u0 + du] x [v0, v0 + dv] whose 3 x 3 values f3 and
/// Simpson estimate `whole` are known.
struct Cubature {
  const SphericalGrid& grid;
  const std::function<double(const DVec3&)>& density;
  const QuadratureOptions& options;
  uint64_t evaluations = 0;
  bool unconverged = false;
  double error = 0.0;

  double f(double u, double v) {
    ++evaluations;
    const double value = density(grid.direction(u, v));
    return std::isfinite(value) ? value : 0.0;
  }
  static double simpson(const double g[5][5], int i0, int j0, double du, double dv) {
    static constexpr double w[3] = {1.0, 4.0, 1.0};
    double s = 0.0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) s += w[i] * w[j] * g[i0 + i][j0 + j];
    return s * du * dv / 36.0;
  }
  double refine(double u0, double v0, double du, double dv, const double f3[3][3], double whole, double tol, int depth) {
    double g[5][5];
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j)
        g[i][j] = (i % 2 == 0 && j % 2 == 0) ? f3[i / 2][j / 2] : f(u0 + 0.25 * du * i, v0 + 0.25 * dv * j);
    double part[2][2], fine = 0.0;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) fine += part[a][b] = simpson(g, 2 * a, 2 * b, 0.5 * du, 0.5 * dv);
    const double difference = std::abs(fine - whole);
    if ((depth >= options.min_depth && difference <= tol) || depth >= options.max_depth) {
      if (difference > tol) unconverged = true;
      error += difference;
      return fine;  // no Richardson step: near a discontinuity the difference is the error itself
    }
    double sum = 0.0;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        double c[3][3];
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) c[i][j] = g[2 * a + i][2 * b + j];
        sum += refine(u0 + 0.5 * du * a, v0 + 0.5 * dv * b, 0.5 * du, 0.5 * dv, c, part[a][b], 0.5 * tol, depth + 1);
      }
    return sum;
  }
};

}  // namespace

SphericalGrid::SphericalGrid(const DVec3& axis, std::vector<double> edges, int sectors)
    : m_z(glm::normalize(axis)), m_edges(std::move(edges)), m_sectors(sectors) {
  assert(m_edges.size() >= 2 && m_edges.front() == 0.0 && m_edges.back() == 2.0 && sectors >= 1);
  assert(std::is_sorted(m_edges.begin(), m_edges.end()));
  basis(m_z, m_x, m_y);
}

SphericalGrid SphericalGrid::uniform(int n_rings, int sectors, const DVec3& axis) {
  return SphericalGrid(axis, uniform_edges(0.0, 2.0, n_rings), sectors);
}

SphericalGrid SphericalGrid::cap(const DVec3& axis, double cap_angle, int n_inner, int n_outer, int sectors) {
  // 1 - cos(angle) = 2 sin^2(angle / 2), exact for small caps
  const double s = std::sin(0.5 * std::min(cap_angle, 3.14159265358979323846));
  const double omc = std::min(2.0 * s * s, 2.0);
  std::vector<double> edges = uniform_edges(0.0, omc, n_inner);
  if (omc < 2.0) {
    const std::vector<double> outer = uniform_edges(omc, 2.0, n_outer);
    edges.insert(edges.end(), outer.begin() + 1, outer.end());
  }
  edges.back() = 2.0;
  return SphericalGrid(axis, std::move(edges), sectors);
}

SphericalGrid SphericalGrid::band(const DVec3& axis, double cos_lo, double cos_hi, int n_band, int sectors) {
  std::vector<double> edges = {0.0};
  const double lo = std::max(1.0 - cos_hi, 1e-12), hi = std::min(1.0 - cos_lo, 2.0 - 1e-12);
  for (int i = 0; i <= n_band; ++i) edges.push_back(lo + (hi - lo) * i / n_band);
  edges.push_back(2.0);
  return SphericalGrid(axis, std::move(edges), sectors);
}

SphericalGrid SphericalGrid::around(const DVec3& x, const std::vector<DVec3>& outline, int n_inner, int sectors) {
  DVec3 mean(0.0);
  for (const DVec3& p : outline) mean += glm::normalize(p - x);
  const DVec3 axis = glm::normalize(mean);
  double widest = 0.0;
  for (const DVec3& p : outline) widest = std::max(widest, std::acos(std::clamp(glm::dot(axis, glm::normalize(p - x)), -1.0, 1.0)));
  const double cap_angle = 1.05 * widest;
  if (cap_angle > 75.0 * M_PI / 180.0) return uniform(n_inner, sectors, axis);
  return cap(axis, cap_angle, n_inner, 2, sectors);
}

int SphericalGrid::cell_of(const DVec3& w) const {
  const DVec3 d = w - m_z;
  const double omc = std::clamp(0.5 * glm::dot(d, d), 0.0, 2.0);  // |w - z|^2 / 2 = 1 - cos
  const int ring = std::clamp(int(std::upper_bound(m_edges.begin(), m_edges.end(), omc) - m_edges.begin()) - 1, 0, rings() - 1);
  double phi = std::atan2(glm::dot(w, m_y), glm::dot(w, m_x));
  if (phi < 0.0) phi += two_pi;
  const int sector = std::clamp(int(phi / two_pi * m_sectors), 0, m_sectors - 1);
  return ring * m_sectors + sector;
}

DVec3 SphericalGrid::direction(double omc, double phi) const {
  const double cos_t = 1.0 - omc, sin_t = std::sqrt(std::max(0.0, omc * (2.0 - omc)));
  return sin_t * std::cos(phi) * m_x + sin_t * std::sin(phi) * m_y + cos_t * m_z;
}

std::string SphericalGrid::describe(int cell) const {
  const int ring = cell / m_sectors, sector = cell % m_sectors;
  auto theta = [](double omc) { return 2.0 * std::asin(std::sqrt(0.5 * omc)) * 180.0 / 3.14159265358979323846; };
  char text[96];
  std::snprintf(text, sizeof text, "theta %.4g-%.4g deg, phi %.4g-%.4g deg", theta(m_edges[size_t(ring)]),
                theta(m_edges[size_t(ring) + 1]), 360.0 * sector / m_sectors, 360.0 * (sector + 1) / m_sectors);
  return text;
}

CellIntegral integrate_cell(const SphericalGrid& grid, const std::function<double(const DVec3&)>& density, int cell,
                            const QuadratureOptions& options) {
  // the nodes stay a relative 1e-6 inside the cell (and the sum is rescaled), so that a
  // discontinuity on a cell edge (the horizon, phi = 0) is seen on the right side: Mitsuba's
  // chi2.py nudges its nodes for the same reason
  constexpr double inset = 1e-6, rescale = 1.0 / ((1.0 - 2.0 * inset) * (1.0 - 2.0 * inset));
  const int ring = cell / grid.sectors(), sector = cell % grid.sectors();
  const double dphi = two_pi / grid.sectors(), width = grid.ring_edge(ring + 1) - grid.ring_edge(ring);
  const double u0 = grid.ring_edge(ring) + inset * width, du = (1.0 - 2.0 * inset) * width;
  const double v0 = dphi * (sector + inset), dv = dphi * (1.0 - 2.0 * inset);
  Cubature c{grid, density, options};
  double f3[3][3], whole = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      f3[i][j] = c.f(u0 + 0.5 * du * i, v0 + 0.5 * dv * j);
      whole += (i == 1 ? 4.0 : 1.0) * (j == 1 ? 4.0 : 1.0) * f3[i][j];
    }
  whole *= du * dv / 36.0;
  const double value = c.refine(u0, v0, du, dv, f3, whole, options.tolerance(cell, std::abs(whole)), 0);
  return CellIntegral{std::max(value * rescale, 0.0), c.error * rescale, !c.unconverged, c.evaluations};
}

CellIntegrals integrate_cells(const SphericalGrid& grid, const std::function<double(const DVec3&)>& density,
                              const QuadratureOptions& options) {
  CellIntegrals out;
  for (int cell = 0; cell < grid.cells(); ++cell) {
    const CellIntegral c = integrate_cell(grid, density, cell, options);
    out.value.push_back(c.value);
    out.error.push_back(c.error);
    out.evaluations += c.evaluations;
    if (!c.converged) ++out.unconverged;
  }
  return out;
}

}  // namespace lancer::test
