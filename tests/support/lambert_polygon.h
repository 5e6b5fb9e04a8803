// Closed forms for irradiance from Lambertian emitters, used as references by light tests.
#pragma once

#include "lancer/core/math.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lancer::test {

/// Irradiance at x (normal n) from a convex polygon of uniform radiance L that x sees entirely
/// above its horizon: Lambert's contour integral E = L/2 sum_i beta_i cos(gamma_i), with beta_i
/// the angle the edge (v_i, v_i+1) subtends and gamma_i the angle between n and that edge's plane
/// normal (oriented towards the polygon's side).
inline double lambert_polygon_irradiance(const std::vector<DVec3>& poly, const DVec3& x, const DVec3& n, double L) {
  double sum = 0.0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const DVec3 a = glm::normalize(poly[i] - x), b = glm::normalize(poly[(i + 1) % poly.size()] - x);
    const double beta = std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0));
    const DVec3 g = glm::normalize(glm::cross(a, b));
    sum += beta * glm::dot(n, g);
  }
  return 0.5 * L * std::abs(sum);
}

/// Irradiance from a sphere light (radius r, distance d to its centre, angle theta between n and
/// the direction to the centre), when the sphere is entirely above the horizon: pi L sin^2(alpha) cos(theta).
inline double sphere_irradiance(double L, double r, double d, double cos_theta) {
  const double sin_alpha = r / d;
  return M_PI * L * sin_alpha * sin_alpha * cos_theta;
}

}  // namespace lancer::test
