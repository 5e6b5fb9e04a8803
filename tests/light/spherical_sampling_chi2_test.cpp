// Chi-square tests of the solid-angle samplers in scene/spherical_sampling.h on their own, with
// no area fallback: directions from sample_spherical_triangle and SphericalRectangle::sample
// against 1 / solid angle inside the shape (hit-tested here in double), and the solid angles
// themselves (the density must integrate to 1); the sphere's cone against its closed form.
// Correctness kind: uniform density on the shape's solid angle, and solid angles, both from the
// geometry; nothing here is a golden.
#include "lancer/light/spherical_sampling.h"
#include "support/chi2.h"
#include "support/ray_shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <cstdio>

namespace lancer {
namespace {

using test::Chi2Options;
using test::Chi2Result;
using test::DirectionSample;
using test::SphericalGrid;

/// The angle a polygon's outline subtends from o, summed over its edges (radians).
double outline_angle(const std::vector<DVec3>& poly, const DVec3& o) {
  double sum = 0.0;
  for (size_t i = 0; i < poly.size(); ++i)
    sum += std::acos(std::clamp(glm::dot(glm::normalize(poly[i] - o), glm::normalize(poly[(i + 1) % poly.size()] - o)), -1.0, 1.0));
  return sum;
}

/// Outline points of a polygon, for the grid.
std::vector<DVec3> outline_points(const std::vector<DVec3>& poly) {
  std::vector<DVec3> p;
  for (size_t i = 0; i < poly.size(); ++i)
    for (int k = 0; k < 32; ++k) p.push_back(poly[i] + (poly[(i + 1) % poly.size()] - poly[i]) * (k / 32.0));
  return p;
}

/// Options for a uniform-in-solid-angle sampler of a polygon seen from o: a float direction is
/// ~1.2e-7 rad off, so about (outline angle x 1.2e-7 / solid angle) of the samples fall just
/// outside; three times that is allowed.
Chi2Options solid_angle_options(const std::string& name, const std::vector<DVec3>& poly, const DVec3& o, double solid_angle) {
  Chi2Options opt;
  opt.name = name;
  opt.samples = 100000;
  opt.seed = test::chi2_seed(name);
  opt.total_probability = 1.0;
  opt.integral_tolerance = 1e-3;
  opt.max_edge_miss_fraction = 3.0 * outline_angle(poly, o) * 1.2e-7 / solid_angle;
  return opt;
}

SphericalGrid polygon_grid(const std::vector<DVec3>& poly, const DVec3& o, bool edge_on) {
  if (!edge_on) return SphericalGrid::around(o, outline_points(poly), 12, 20);
  const DVec3 n = glm::normalize(glm::cross(poly[1] - poly[0], poly[2] - poly[0]));
  double lo = 1.0, hi = -1.0;
  for (const DVec3& p : outline_points(poly)) {
    const double c = glm::dot(n, glm::normalize(p - o));
    lo = std::min(lo, c), hi = std::max(hi, c);
  }
  const double margin = 0.1 * (hi - lo);
  return SphericalGrid::band(n, lo - margin, hi + margin, 8, 48);
}

// --- spherical triangles ----------------------------------------------------------------------

struct TriangleCase {
  std::string name;
  DVec3 a, b, c, o;
  bool edge_on = false;      // o close to the triangle's plane: a band grid about its normal
  uint64_t samples = 100000;
  bool failing_today = false;  // a finding: instantiated as DISABLED_FailingToday/...
};

/// The cases that pass today, or those that fail (gtest and CTest skip the suites whose name
/// starts with DISABLED_; run them with --gtest_also_run_disabled_tests).
template <typename Case>
std::vector<Case> select(const std::vector<Case>& all, bool failing) {
  std::vector<Case> out;
  for (const Case& c : all)
    if (c.failing_today == failing) out.push_back(c);
  return out;
}

/// How far (radians) unit w lies outside the spherical triangle of the directions from o to
/// (a, b, c): the largest angle beyond one of its three great circles (<= 0 inside).
double outside_angle(const DVec3& w, const DVec3& o, const DVec3& pa, const DVec3& pb, const DVec3& pc) {
  const DVec3 v[3] = {glm::normalize(pa - o), glm::normalize(pb - o), glm::normalize(pc - o)};
  const double orient = glm::dot(v[0], glm::cross(v[1], v[2])) > 0.0 ? 1.0 : -1.0;
  double worst = -INFINITY;
  for (int i = 0; i < 3; ++i)
    worst = std::max(worst, -std::asin(orient * glm::dot(glm::normalize(glm::cross(v[i], v[(i + 1) % 3])), w)));
  return worst;
}

/// A float unit vector is within ~1e-7 rad of the exact one; a few roundings on the way allowed.
constexpr double rounding_angle = 5e-7;

void PrintTo(const TriangleCase& c, std::ostream* os) { *os << c.name; }  // test names without bytes

class SphericalTriangleChi2 : public ::testing::TestWithParam<TriangleCase> {};

TEST_P(SphericalTriangleChi2, DirectionsAreUniformInTheTrianglesSolidAngle) {
  const TriangleCase& t = GetParam();
  const Vec3 a(t.a), b(t.b), c(t.c), o(t.o);
  const double omega = spherical_triangle_solid_angle(a, b, c, o);
  // the reported pdf is checked against the density at the sample's own direction, where a
  // direction up to rounding_angle outside the triangle still counts as inside
  double worst_outside = 0.0;
  auto sample = [&](const Vec2& u, float) {
    DirectionSample s(sample_spherical_triangle(a, b, c, o, u.x, u.y), 1.0 / omega);
    const double out = outside_angle(glm::normalize(s.w), t.o, t.a, t.b, t.c);
    worst_outside = std::max(worst_outside, out);
    s.point_pdf = out <= rounding_angle ? 1.0 / omega : 0.0;
    return std::optional<DirectionSample>(s);
  };
  auto pdf = [&](const DVec3& w) { return test::ray_triangle(DVec3(o), w, DVec3(a), DVec3(b), DVec3(c)) ? 1.0 / omega : 0.0; };
  const std::vector<DVec3> poly = {DVec3(a), DVec3(b), DVec3(c)};
  Chi2Options opt = solid_angle_options("spherical-triangle-" + t.name, poly, DVec3(o), omega);
  opt.samples = t.samples;
  opt.max_edge_miss_fraction = 1.0;  // within rounding_angle: rounding; beyond: a pdf mismatch
  const Chi2Result r = test::chi2_direction_test(polygon_grid(poly, DVec3(o), t.edge_on), sample, pdf, opt);
  std::printf("%s (solid angle %.3g sr, worst %.2g rad outside)\n", r.summary.c_str(), omega, worst_outside);
  EXPECT_TRUE(r.passed()) << r.report;
}

const DVec3 ta(0.2, -0.4, 1.0), tb(1.1, 0.1, 1.2), tc(-0.3, 0.7, 0.9);

// Failing today (findings) for the raw sampler, which is why triangle lights sample by area below
// 2e-3 sr and within 1e-2 of their size from the plane (use_spherical_triangle; the light-level
// cases in area_light_chi2_test.cpp pass):
// - small solid angles: at 4.4e-4 sr (just above the 3e-4 sr below which emitters switch to area
//   sampling) 0.4 % of the directions fall outside the triangle, by up to 3.3e-6 rad (1.6e-4 of
//   its angular size; 40 float ulps), nearly all with u1 < 0.1 or > 0.9, i.e. along edge (a, b):
//   Arvo's q and sqrt(1 - q^2) lose digits when the triangle is small; at 1e6 samples the
//   histogram rejects too (p = 2e-55, the excess in the cells at its vertices). At 1.1e-3 sr the
//   worst is 2.5e-6 rad (p ~ 0.01-0.1 at 1e6); at 2.5e-3 sr 1.1e-6 (distance_16); at 1e-2 sr
//   rounding level (5e-8, distance_8).
// - edge_on, a point 1e-3 in front of the triangle's plane, 0.6 past a vertex (a thin spherical
//   triangle, 3.4e-4 sr): 15 % of the directions outside the triangle, 13.5 % by more than
//   rounding (up to 4.9e-4 rad), p = 0.
std::vector<TriangleCase> triangle_cases() {
  const DVec3 centroid = (ta + tb + tc) / 3.0, n = glm::normalize(glm::cross(tb - ta, tc - ta));
  const DVec3 beyond = tb + 0.6 * glm::normalize(tb - centroid);
  return {
      {"mid", ta, tb, tc, DVec3(0.0)},
      {"mid_reversed", ta, tc, tb, DVec3(0.0)},
      {"near", ta, tb, tc, centroid - 0.03 * n + DVec3(0.05, 0.0, 0.0)},
      // 1e-2 sr: precise to rounding; 2.5e-3 sr: 1.1e-6 rad outside already
      {"distance_8", ta, tb, tc, centroid - 8.0 * n},
      {"distance_16", ta, tb, tc, centroid - 16.0 * n, false, 1000000, true},
      // ~1e-3 sr, and ~4.4e-4 sr (1e6 samples: every seed shows it, and the histogram too)
      {"small", ta, tb, tc, centroid - 24.0 * n, false, 1000000, true},
      {"cutoff", ta, tb, tc, centroid - 38.0 * n, false, 1000000, true},
      // 0.02 beyond the triangle's plane and 0.6 past its edge: a thin sliver; then 1e-3
      {"grazing", ta, tb, tc, beyond - 0.02 * n, true},
      {"edge_on", ta, tb, tc, beyond - 1e-3 * n, true, 100000, true},
      // an obtuse, needle-like triangle
      {"needle", DVec3(-1.0, 0.0, 1.0), DVec3(1.0, 0.05, 1.0), DVec3(0.9, 0.12, 1.1), DVec3(0.0)},
  };
}

std::string triangle_name(const ::testing::TestParamInfo<TriangleCase>& info) { return info.param.name; }
INSTANTIATE_TEST_SUITE_P(Shapes, SphericalTriangleChi2, ::testing::ValuesIn(select(triangle_cases(), false)), triangle_name);
INSTANTIATE_TEST_SUITE_P(DISABLED_FailingToday, SphericalTriangleChi2, ::testing::ValuesIn(select(triangle_cases(), true)), triangle_name);

// --- spherical rectangles ---------------------------------------------------------------------

struct RectangleCase {
  std::string name;
  DVec3 o;  // in the rectangle's frame: corner (0,0,0), edges 1.2 x and 0.8 y, normal +z
  bool failing_today = false;
};

void PrintTo(const RectangleCase& c, std::ostream* os) { *os << c.name; }

class SphericalRectangleChi2 : public ::testing::TestWithParam<RectangleCase> {};

TEST_P(SphericalRectangleChi2, DirectionsAreUniformInTheRectanglesSolidAngle) {
  const RectangleCase& t = GetParam();
  // a rotated rectangle: edges along (cos 0.4, sin 0.4, 0.3)-ish directions, orthogonal
  const DVec3 eu = glm::normalize(DVec3(std::cos(0.4), std::sin(0.4), 0.3)) * 1.2;
  const DVec3 ev = glm::normalize(glm::cross(DVec3(0.2, -0.1, 1.0), eu)) * 0.8;
  const DVec3 n = glm::normalize(glm::cross(eu, ev)), corner(0.3, -0.2, 1.0);
  const DVec3 o = corner + t.o.x * eu / 1.2 + t.o.y * ev / 0.8 + t.o.z * n;
  const SphericalRectangle sr{Vec3(corner), Vec3(eu), Vec3(ev), Vec3(o)};
  const double omega = sr.solid_angle;
  // sample() clamps (a, b) to [0,1]^2: a point exactly on an edge is a direction it put outside
  // (u or v exactly 0 or 1 aside, which 24-bit uniforms give ~1e-7 of the time)
  uint64_t clamped = 0;
  auto sample = [&](const Vec2& u, float) {
    const Vec2 ab = sr.sample(u.x, u.y);
    if ((ab.x == 0.0f && u.x != 0.0f) || ab.x == 1.0f || (ab.y == 0.0f && u.y != 0.0f) || ab.y == 1.0f) ++clamped;
    const DVec3 p = corner + double(ab.x) * eu + double(ab.y) * ev;
    return std::optional<DirectionSample>(DirectionSample(glm::normalize(p - o), 1.0 / omega));
  };
  auto pdf = [&](const DVec3& w) { return test::ray_parallelogram(o, w, corner, eu, ev) ? 1.0 / omega : 0.0; };
  const std::vector<DVec3> poly = {corner, corner + eu, corner + eu + ev, corner + ev};
  Chi2Options opt = solid_angle_options("spherical-rectangle-" + t.name, poly, o, omega);
  opt.max_edge_miss_fraction = 1.0;  // misses are points on an edge: counted as clamped
  const Chi2Result r = test::chi2_direction_test(polygon_grid(poly, o, t.o.z < 0.1), sample, pdf, opt);
  std::printf("%s (solid angle %.3g sr, %llu clamped)\n", r.summary.c_str(), omega, (unsigned long long)clamped);
  EXPECT_TRUE(r.passed()) << r.report;
  EXPECT_LE(double(clamped), 1e-5 * double(r.samples)) << "samples clamped onto an edge";
}

// Failing today (findings) for the raw sampler at extremes the rectangle light no longer uses
// (it samples by area within 1e-3 of its size from its plane and below 3e-4 sr):
// - edge_on: from a point 1e-3 (or 3e-4, 1e-4) in front of the rectangle's plane, 0.3 beyond an
//   edge, the float acos of nearly opposite edge normals loses half its digits: the solid angle
//   is off by 0.3 % (1e-3), 10 % (3e-4 beyond a y edge) and 60 % (1e-4 beyond x1), and the
//   directions do not follow it (p = 0).
// - grazing (0.02 in front of the plane, 0.7 beyond an edge; 1.3e-2 sr): 8e-5 of the samples up
//   to 1.4e-3 of the edge length (1e-3 rad) beyond the x edges, clamped. The histogram passes at
//   1e5 samples; the clamped points are the failure.
// small (1.1e-3 sr) and cutoff (3.8e-4 sr) failed the same way (2-3e-4 of the samples clamped)
// until sample() took its angle relative to pi and xu without 1 - cu^2 (2026-12-17).
const std::vector<RectangleCase> rectangle_cases = {
    {"mid", {0.5, 0.3, 1.0}},        {"near", {0.7, 0.2, 0.03}},         {"off_corner", {-0.8, -0.6, 0.5}},
    {"distance_5", {0.6, 0.4, 5.0}}, {"small", {0.6, 0.4, 30.0}},       {"cutoff", {0.6, 0.4, 50.0}},
    {"grazing", {1.9, 0.5, 0.02}, true}, {"edge_on", {1.5, 0.4, 1e-3}, true}};
std::string rectangle_name(const ::testing::TestParamInfo<RectangleCase>& info) { return info.param.name; }
INSTANTIATE_TEST_SUITE_P(Places, SphericalRectangleChi2, ::testing::ValuesIn(select(rectangle_cases, false)), rectangle_name);
INSTANTIATE_TEST_SUITE_P(DISABLED_FailingToday, SphericalRectangleChi2, ::testing::ValuesIn(select(rectangle_cases, true)), rectangle_name);

// --- the sphere's cone ------------------------------------------------------------------------

TEST(SphereCone, OneMinusCosMatchesTheClosedFormWithoutCancellation) {
  // 1 - cos(alpha) with sin(alpha) = r / d, in double: 1 - sqrt(1 - (r/d)^2), written as
  // (r/d)^2 / (1 + sqrt(1 - (r/d)^2)) only here, in double, so it is exact to ~1e-16
  const Vec3 c(0.3f, -0.2f, 1.0f);
  for (double d : {0.5001, 0.52, 0.75, 1.0, 2.0, 10.0, 212.0, 5000.0}) {
    const Vec3 o = c + Vec3(glm::normalize(DVec3(0.6, 0.48, 0.64)) * d);
    const double dd = glm::length(DVec3(o) - DVec3(c)), s2 = 0.25 / (dd * dd);
    const double exact = s2 / (1.0 + std::sqrt(1.0 - s2));
    EXPECT_NEAR(sphere_cone_one_minus_cos(c, 0.5f, o) / exact, 1.0, 2e-5) << d;
  }
  EXPECT_EQ(sphere_cone_one_minus_cos(c, 0.5f, c + Vec3(0.1f, 0.2f, 0.1f)), 0.0f);  // inside
}

}  // namespace
}  // namespace lancer
