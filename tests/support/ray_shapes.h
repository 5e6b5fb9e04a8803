// Ray-shape intersections in double precision for tests: where a direction from a point meets a
// light's shape, so that a test can ask the light's pdf for that direction.
#pragma once

#include "lancer/core/math.h"

#include <cmath>
#include <optional>

namespace lancer::test {

/// Distance t > 0 along unit d from o to the triangle (a, b, c) (Moller-Trumbore), if it hits.
inline std::optional<double> ray_triangle(const DVec3& o, const DVec3& d, const DVec3& a, const DVec3& b, const DVec3& c) {
  const DVec3 e1 = b - a, e2 = c - a, pv = glm::cross(d, e2);
  const double det = glm::dot(e1, pv);
  if (det == 0.0) return std::nullopt;
  const DVec3 s = o - a;
  const double u = glm::dot(s, pv) / det;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const DVec3 q = glm::cross(s, e1);
  const double v = glm::dot(d, q) / det;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  const double t = glm::dot(e2, q) / det;
  return t > 0.0 ? std::optional<double>(t) : std::nullopt;
}

/// Distance t > 0 along d to the parallelogram corner + a eu + b ev, (a, b) in [0,1]^2.
inline std::optional<double> ray_parallelogram(const DVec3& o, const DVec3& d, const DVec3& corner, const DVec3& eu, const DVec3& ev) {
  if (auto t = ray_triangle(o, d, corner, corner + eu, corner + eu + ev)) return t;
  return ray_triangle(o, d, corner, corner + eu + ev, corner + ev);
}

/// Distance t > 0 along d to the disk (centre c, unit normal n, radius r).
inline std::optional<double> ray_disk(const DVec3& o, const DVec3& d, const DVec3& c, const DVec3& n, double r) {
  const double dn = glm::dot(d, n);
  if (dn == 0.0) return std::nullopt;
  const double t = glm::dot(c - o, n) / dn;
  if (!(t > 0.0)) return std::nullopt;
  const DVec3 p = o + t * d - c;
  return glm::dot(p, p) <= r * r ? std::optional<double>(t) : std::nullopt;
}

/// Distance t > 0 along unit d to the first point of the sphere (centre c, radius r) in front of o.
inline std::optional<double> ray_sphere(const DVec3& o, const DVec3& d, const DVec3& c, double r) {
  const DVec3 f = o - c;
  const double b = glm::dot(f, d);
  const DVec3 l = f - b * d;  // the ray's closest approach to the centre, without cancellation
  const double disc = r * r - glm::dot(l, l);
  if (disc < 0.0) return std::nullopt;
  const double q = -(b + std::copysign(std::sqrt(disc), b)), cq = glm::dot(f, f) - r * r;
  double t0 = cq / q, t1 = q;
  if (t0 > t1) std::swap(t0, t1);
  if (t0 > 0.0) return t0;
  if (t1 > 0.0) return t1;
  return std::nullopt;
}

}  // namespace lancer::test
