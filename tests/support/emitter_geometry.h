// Independent double-precision geometry of lancer's area lights for tests: where a direction
// from x first meets an Emitter, whether a point lies on it, what fraction of it can reach x,
// the outline x sees, and a spherical grid fitted to it.
// The light's own intersect() is not used: this is the test's independent geometry.
#pragma once

#include "lancer/light/light.h"
#include "support/ray_shapes.h"
#include "support/spherical_grid.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace lancer::test {

struct TestHit {
  DVec3 p, n;  // point, front normal
  uint32_t primitive = 0;
};

inline bool two_sided(const RenderLight& e) {
  const AreaEmission* a = area_emission(e);
  return a && a->two_sided;
}

/// The first point of the light along x + t w (t > 0), in double precision.
inline std::optional<TestHit> first_hit(const RenderLight& light, const DVec3& x, const DVec3& w) {
  if (const auto* e = std::get_if<RectangleLight>(&light)) {
    if (auto t = ray_parallelogram(x, w, DVec3(e->corner), DVec3(e->edge_u), DVec3(e->edge_v)))
      return TestHit{x + *t * w, glm::normalize(glm::cross(DVec3(e->edge_u), DVec3(e->edge_v)))};
  } else if (const auto* d = std::get_if<DiskLight>(&light)) {
    if (auto t = ray_disk(x, w, DVec3(d->center), DVec3(d->normal), d->radius)) return TestHit{x + *t * w, DVec3(d->normal)};
  } else if (const auto* s = std::get_if<SphereLight>(&light)) {
    if (auto t = ray_sphere(x, w, DVec3(s->center), s->radius)) {
      const DVec3 p = x + *t * w;
      return TestHit{p, glm::normalize(p - DVec3(s->center))};
    }
  } else if (const auto* m = std::get_if<TriangleMeshLight>(&light)) {
    std::optional<TestHit> best;
    double t_best = INFINITY;
    for (uint32_t i = 0; i < m->triangles.size(); ++i) {
      const EmitterTriangle& tr = m->triangles[i];
      const DVec3 a(tr.p0), b(tr.p1), c(tr.p2);
      if (auto t = ray_triangle(x, w, a, b, c); t && *t < t_best) {
        t_best = *t;
        DVec3 n = glm::normalize(glm::cross(b - a, c - a));
        if (glm::dot(n, DVec3(tr.n)) < 0.0) n = -n;  // the front the light was given
        best = TestHit{x + *t * w, n, i};
      }
    }
    return best;
  }
  return std::nullopt;
}

/// Whether p lies on the light (on triangle `primitive` of a mesh), to 1e-5 (a hundred float ulps
/// of coordinates near 1).
inline bool on_light(const RenderLight& light, const DVec3& p, uint32_t primitive) {
  constexpr double tol = 1e-5;
  auto in = [](double v) { return v >= -tol && v <= 1.0 + tol; };
  if (const auto* e = std::get_if<RectangleLight>(&light)) {
    const DVec3 d = p - DVec3(e->corner), u(e->edge_u), v(e->edge_v);
    return std::abs(glm::dot(d, glm::normalize(glm::cross(u, v)))) < tol && in(glm::dot(d, u) / glm::dot(u, u)) &&
           in(glm::dot(d, v) / glm::dot(v, v));
  }
  if (const auto* e = std::get_if<DiskLight>(&light)) {
    const DVec3 d = p - DVec3(e->center);
    return std::abs(glm::dot(d, DVec3(e->normal))) < tol && glm::length(d) <= e->radius + tol;
  }
  if (const auto* e = std::get_if<SphereLight>(&light)) return std::abs(glm::length(p - DVec3(e->center)) - e->radius) < tol;
  if (const auto* e = std::get_if<TriangleMeshLight>(&light)) {
    const EmitterTriangle& t = e->triangles[primitive];
    const DVec3 a(t.p0), e1 = DVec3(t.p1) - a, e2 = DVec3(t.p2) - a, d = p - a, n = glm::cross(e1, e2);
    const double b1 = glm::dot(glm::cross(d, e2), n) / glm::dot(n, n), b2 = glm::dot(glm::cross(e1, d), n) / glm::dot(n, n);
    return std::abs(glm::dot(d, glm::normalize(n))) < tol && in(b1) && in(b2) && in(b1 + b2);
  }
  return false;
}

/// The fraction of the light's sampling domain that can reach x: what the density integrates to.
inline double reachable_fraction(const RenderLight& light, const DVec3& x, LightSampling s) {
  const bool both = two_sided(light);
  auto facing = [&](const DVec3& p, const DVec3& n) { return both || glm::dot(x - p, n) > 0.0; };
  if (const auto* e = std::get_if<RectangleLight>(&light)) return facing(DVec3(e->corner), DVec3(e->normal)) ? 1.0 : 0.0;
  if (const auto* e = std::get_if<DiskLight>(&light)) return facing(DVec3(e->center), DVec3(e->normal)) ? 1.0 : 0.0;
  if (const auto* e = std::get_if<SphereLight>(&light)) {
    const double d = glm::length(x - DVec3(e->center)), r = e->radius;
    if (d <= r) return both ? 1.0 : 0.0;  // inside: every point, seen from its back
    if (s == LightSampling::SolidAngle) return 1.0;
    // area sampling: the cap visible from x is (1 - r / d) / 2 of the sphere's area
    return 0.5 * (1.0 - r / d);
  }
  if (const auto* e = std::get_if<TriangleMeshLight>(&light)) {
    double reach = 0.0, total = 0.0;
    for (const EmitterTriangle& t : e->triangles) {
      const DVec3 a(t.p0), b(t.p1), c(t.p2);
      const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
      total += area;
      if (facing(a, DVec3(t.n))) reach += area;
    }
    return reach / total;
  }
  return 0.0;
}

/// Points on the outline of the part of the light x sees (the sphere: its centre), for the extent
/// of the directions to it.
inline std::vector<DVec3> outline(const RenderLight& light, const DVec3& x) {
  std::vector<DVec3> p;
  auto edge = [&](const DVec3& a, const DVec3& b) {
    for (int i = 0; i < 64; ++i) p.push_back(a + (b - a) * (i / 64.0));
  };
  if (const auto* e = std::get_if<RectangleLight>(&light)) {
    const DVec3 c(e->corner), u(e->edge_u), v(e->edge_v);
    edge(c, c + u), edge(c + u, c + u + v), edge(c + u + v, c + v), edge(c + v, c);
  } else if (const auto* d = std::get_if<DiskLight>(&light)) {
    for (int i = 0; i < 256; ++i) {
      const double phi = 2.0 * M_PI * i / 256;
      p.push_back(DVec3(d->center) + double(d->radius) * (std::cos(phi) * DVec3(d->tangent) + std::sin(phi) * DVec3(d->bitangent)));
    }
  } else if (const auto* s = std::get_if<SphereLight>(&light)) {
    p.push_back(DVec3(s->center));
  } else if (const auto* m = std::get_if<TriangleMeshLight>(&light)) {
    for (const EmitterTriangle& t : m->triangles)
      if (glm::dot(x - DVec3(t.p0), DVec3(t.n)) > 0.0)  // those that face x
        edge(DVec3(t.p0), DVec3(t.p1)), edge(DVec3(t.p1), DVec3(t.p2)), edge(DVec3(t.p2), DVec3(t.p0));
  }
  return p;
}

/// The light's front normal (for a mesh: the area-weighted normal of the triangles facing x).
inline DVec3 plane_normal(const RenderLight& light, const DVec3& x) {
  if (const auto* e = std::get_if<RectangleLight>(&light)) return glm::normalize(glm::cross(DVec3(e->edge_u), DVec3(e->edge_v)));
  if (const auto* e = std::get_if<DiskLight>(&light)) return DVec3(e->normal);
  DVec3 sum(0.0);
  if (const auto* e = std::get_if<TriangleMeshLight>(&light)) {
    for (const EmitterTriangle& t : e->triangles) {
      const DVec3 n = glm::cross(DVec3(t.p1 - t.p0), DVec3(t.p2 - t.p0)) * (glm::dot(glm::cross(t.p1 - t.p0, t.p2 - t.p0), t.n) < 0.0f ? -1.0 : 1.0);
      if (glm::dot(x - DVec3(t.p0), n) > 0.0) sum += n;
    }
  }
  return glm::normalize(sum);
}

/// The grid for a light seen from x: a cap just holding the directions to the light (the whole
/// sphere when x is close); for a light seen edge-on, a band of thin rings about the light's
/// normal holding the directions to its outline, in 7.5-degree sectors, so that the thin sliver
/// the light makes is resolved in many cells.
inline SphericalGrid light_grid(const RenderLight& light, const DVec3& x, bool edge_on) {
  if (edge_on) {
    const DVec3 n = plane_normal(light, x);
    double lo = 1.0, hi = -1.0;
    for (const DVec3& p : outline(light, x)) {
      const double c = glm::dot(n, glm::normalize(p - x));
      lo = std::min(lo, c), hi = std::max(hi, c);
    }
    const double margin = 0.1 * (hi - lo);
    return SphericalGrid::band(n, lo - margin, hi + margin, 8, 48);
  }
  if (const auto* e = std::get_if<SphereLight>(&light)) {
    const DVec3 axis = glm::normalize(DVec3(e->center) - x);
    const double d = glm::length(DVec3(e->center) - x), r = e->radius;
    return d < 1.2 * r ? SphericalGrid::uniform(12, 20, axis) : SphericalGrid::cap(axis, 1.02 * std::asin(r / d), 12, 2, 20);
  }
  return SphericalGrid::around(x, outline(light, x), 12, 20);
}

}  // namespace lancer::test
