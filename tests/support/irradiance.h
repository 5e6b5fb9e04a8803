// Irradiance from Lambertian emitters computed independently of lancer's code: numerical
// quadrature over the emitter's surface (for any planar polygon) and the sphere's closed form.
#pragma once

#include "lancer/core/math.h"

#include <cmath>
#include <functional>
#include <vector>

namespace lancer::test {

/// Irradiance at x (normal n) from the planar polygon `poly` (convex, fan-triangulated from
/// vertex 0) emitting radiance(point) from the side `front` points to, by midpoint quadrature
/// on a barycentric grid of `n` cells per edge of every triangle (n^2 cells each).
inline double polygon_irradiance_quadrature(const std::vector<DVec3>& poly, const DVec3& front, const DVec3& x, const DVec3& n,
                                            const std::function<double(const DVec3&)>& radiance, int cells = 300) {
  double e = 0.0;
  const DVec3 nl = glm::normalize(front);
  for (size_t t = 1; t + 1 < poly.size(); ++t) {
    const DVec3 a = poly[0], ab = (poly[t] - a) / double(cells), ac = (poly[t + 1] - a) / double(cells);
    const double cell = 0.5 * glm::length(glm::cross(ab, ac));
    for (int i = 0; i < cells; ++i) {
      for (int j = 0; i + j < cells; ++j) {
        // the upright small triangle of cell (i, j), and the inverted one when it fits
        for (int k = 0; k < (i + j + 1 < cells ? 2 : 1); ++k) {
          const double o = k == 0 ? 1.0 / 3.0 : 2.0 / 3.0;
          const DVec3 c = a + (double(i) + o) * ab + (double(j) + o) * ac;
          const DVec3 d = c - x;
          const double r2 = glm::dot(d, d), r = std::sqrt(r2);
          const double cos_x = glm::dot(n, d) / r, cos_l = -glm::dot(nl, d) / r;
          if (cos_x > 0.0 && cos_l > 0.0) e += radiance(c) * cos_x * cos_l / r2 * cell;
        }
      }
    }
  }
  return e;
}

/// The same with uniform radiance L.
inline double polygon_irradiance_quadrature(const std::vector<DVec3>& poly, const DVec3& front, const DVec3& x, const DVec3& n,
                                            double L, int cells = 300) {
  return polygon_irradiance_quadrature(poly, front, x, n, [L](const DVec3&) { return L; }, cells);
}

/// Irradiance from a sphere light (radius r, distance d to its centre, angle theta between n and
/// the direction to the centre), when the sphere is entirely above the horizon: pi L sin^2(alpha) cos(theta).
inline double sphere_irradiance(double L, double r, double d, double cos_theta) {
  const double sin_alpha = r / d;
  return M_PI * L * sin_alpha * sin_alpha * cos_theta;
}

}  // namespace lancer::test
