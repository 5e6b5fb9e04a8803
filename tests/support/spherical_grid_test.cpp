// The spherical grid and its cell quadrature against exact solid angles and closed-form
// integrals (caps, a narrow power-cosine lobe) on grids whose axis differs from the features'.
#include "support/spherical_grid.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lancer::test {
namespace {

constexpr double two_pi = 2.0 * M_PI;

TEST(SphericalGrid, EveryCellContainsItsCentre) {
  const SphericalGrid grid = SphericalGrid::cap(glm::normalize(DVec3(0.3, -0.5, 0.8)), 0.2, 6, 4, 12);
  ASSERT_EQ(grid.cells(), 10 * 12);
  for (int c = 0; c < grid.cells(); ++c) {
    const int ring = c / grid.sectors(), sector = c % grid.sectors();
    const double omc = 0.5 * (grid.ring_edge(ring) + grid.ring_edge(ring + 1));
    const DVec3 w = grid.direction(omc, two_pi * (sector + 0.5) / grid.sectors());
    EXPECT_NEAR(glm::length(w), 1.0, 1e-14);
    EXPECT_EQ(grid.cell_of(w), c) << grid.describe(c);
  }
  // the cap's edge: 1 - cos(0.2)
  EXPECT_NEAR(grid.ring_edge(6), 1.0 - std::cos(0.2), 1e-15);
}

TEST(SphericalGrid, ConstantIntegratesToEachCellsSolidAngle) {
  const SphericalGrid grid = SphericalGrid::uniform(10, 20);
  const CellIntegrals r = integrate_cells(grid, [](const DVec3&) { return 1.0; });
  double total = 0.0;
  for (double v : r.value) {
    EXPECT_NEAR(v, 4.0 * M_PI / 200.0, 1e-13);
    total += v;
  }
  EXPECT_NEAR(total, 4.0 * M_PI, 1e-12);
  EXPECT_EQ(r.unconverged, 0);
}

TEST(SphericalGrid, DiscontinuousCapIntegratesToItsSolidAngle) {
  // the indicator of a cap of half-angle 0.4 about an axis 0.5 rad away from the grid's axis:
  // its edge crosses cells obliquely, as a light's silhouette does
  const DVec3 axis = glm::normalize(DVec3(std::sin(0.5), 0.0, std::cos(0.5)));
  const double cos_cap = std::cos(0.4);
  const SphericalGrid grid = SphericalGrid::uniform(12, 24);
  QuadratureOptions q;
  q.tolerance = [](int, double estimate) { return 1e-4 * estimate + 1e-7; };
  const CellIntegrals r = integrate_cells(grid, [&](const DVec3& w) { return glm::dot(w, axis) >= cos_cap ? 1.0 : 0.0; }, q);
  double total = 0.0;
  for (double v : r.value) total += v;
  const double exact = two_pi * (1.0 - cos_cap);
  EXPECT_NEAR(total / exact, 1.0, 2e-4) << r.evaluations << " evaluations";
}

TEST(SphericalGrid, NarrowLobeIntegratesToOne) {
  // (n + 1) / (2 pi) cos^n over the hemisphere of its axis is 1; n = 2000 is about as narrow as
  // GGX at alpha 0.05 (half width ~ 0.03 rad); the grid's axis is 0.01 rad off the lobe's
  const double n = 2000.0;
  const DVec3 lobe = glm::normalize(DVec3(0.2, 0.1, 1.0));
  const DVec3 off = glm::normalize(lobe + DVec3(0.01, 0.0, 0.0));
  const SphericalGrid grid = SphericalGrid::cap(off, 0.15, 10, 6, 16);
  const CellIntegrals r = integrate_cells(grid, [&](const DVec3& w) {
    const double c = glm::dot(w, lobe);
    return c > 0.0 ? (n + 1.0) / two_pi * std::pow(c, n) : 0.0;
  });
  double total = 0.0;
  for (double v : r.value) total += v;
  EXPECT_NEAR(total, 1.0, 1e-4);
}

}  // namespace
}  // namespace lancer::test
