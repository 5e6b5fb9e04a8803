// A partition of the sphere of directions into (cos theta, phi) cells about any axis, and the
// integral of a density over each cell by adaptive Simpson quadrature.
#pragma once

#include "lancer/core/math.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace lancer::test {

/// Rings of 1 - cos(theta) about `axis` (theta the angle to the axis), each cut into equal
/// sectors of phi. Rings are given by their edges in 1 - cos(theta), from 0 to 2: cells of one
/// ring have equal solid angle. Working in 1 - cos keeps a small cap (a far light) precise.
class SphericalGrid {
 public:
  SphericalGrid(const DVec3& axis, std::vector<double> one_minus_cos_edges, int sectors);
  /// n_rings rings uniform in cos(theta) over the whole sphere.
  static SphericalGrid uniform(int n_rings, int sectors, const DVec3& axis = DVec3(0.0, 0.0, 1.0));
  /// n_inner rings uniform in cos(theta) inside the cap of half-angle cap_angle (radians) about
  /// the axis, then n_outer rings uniform in cos(theta) over the rest of the sphere.
  static SphericalGrid cap(const DVec3& axis, double cap_angle, int n_inner, int n_outer, int sectors);
  /// n_band rings uniform in cos(theta) over cos_lo <= cos(theta) <= cos_hi (a thin band: what
  /// a planar light seen edge-on covers, about its normal), one ring on either side.
  static SphericalGrid band(const DVec3& axis, double cos_lo, double cos_hi, int n_band, int sectors);
  /// A grid for the directions from x to a bounded shape given by points of its outline: a cap
  /// about their mean direction just holding them all (n_inner rings inside, 2 outside), or
  /// rings uniform in cos(theta) over the whole sphere when the cap would pass 75 degrees.
  static SphericalGrid around(const DVec3& x, const std::vector<DVec3>& outline, int n_inner, int sectors);

  int cells() const { return rings() * m_sectors; }
  int rings() const { return int(m_edges.size()) - 1; }
  int sectors() const { return m_sectors; }
  /// The cell of unit direction w (every direction has one).
  int cell_of(const DVec3& w) const;
  /// The unit direction at (1 - cos theta, phi).
  DVec3 direction(double one_minus_cos, double phi) const;
  /// "theta 10.0-12.5 deg, phi 30-45 deg" (theta measured from the axis).
  std::string describe(int cell) const;
  double ring_edge(int i) const { return m_edges[size_t(i)]; }
  const DVec3& axis() const { return m_z; }

 private:
  DVec3 m_x, m_y, m_z;
  std::vector<double> m_edges;
  int m_sectors;
};

struct CellIntegrals {
  std::vector<double> value;       // integral of the density over each cell (solid angle)
  std::vector<double> error;       // estimated quadrature error of each cell
  int unconverged = 0;             // cells that reached the depth limit with error above tolerance
  uint64_t evaluations = 0;        // density evaluations
};

struct QuadratureOptions {
  int min_depth = 2;   // every cell is split at least into 4^min_depth rectangles (finds small features)
  int max_depth = 8;   // the finest rectangle is 1/2^max_depth of the cell on each side
  /// The absolute error allowed in a cell, from its index and a first (3 x 3-point) estimate.
  std::function<double(int cell, double estimate)> tolerance = [](int, double estimate) { return 1e-4 * estimate + 1e-9; };
};

struct CellIntegral {
  double value = 0.0, error = 0.0;
  bool converged = true;
  uint64_t evaluations = 0;
};

/// The integral over one cell (see integrate_cells).
CellIntegral integrate_cell(const SphericalGrid& grid, const std::function<double(const DVec3&)>& density, int cell,
                            const QuadratureOptions& options);

/// Integral of density(w) over each cell of the grid, by adaptive Simpson cubature in
/// (1 - cos theta, phi) (measure d(1 - cos theta) dphi = solid angle): each rectangle compares
/// 3 x 3-point Simpson with its 5 x 5-point composite and splits in four where they differ by
/// more than its share of the tolerance (halved per level, so that a discontinuity line, such as
/// a light's silhouette, costs O(2^depth) rectangles and not O(4^depth)).
CellIntegrals integrate_cells(const SphericalGrid& grid, const std::function<double(const DVec3&)>& density,
                              const QuadratureOptions& options = {});

}  // namespace lancer::test
