// The float solid angle of SphericalRectangle against a double-precision reference: the sum of
// the Van Oosterom-Strackee solid angles of the two triangles that make up the rectangle, from
// points near, far, grazing, behind, and for a tiny rectangle far from the origin. The previous
// formula (four atan2 of the edge normals' angles, summed minus 2 pi) is kept here as a copy, to
// show the current one is no worse at each point.
// Correctness kind: closed form from the geometry (computed in double here); nothing is a golden.
#include "lancer/light/spherical_sampling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace lancer {
namespace {

/// Van Oosterom & Strackee in double.
double triangle_solid_angle(const DVec3& a, const DVec3& b, const DVec3& c, const DVec3& o) {
  const DVec3 ra = a - o, rb = b - o, rc = c - o;
  const double la = glm::length(ra), lb = glm::length(rb), lc = glm::length(rc);
  const double num = std::abs(glm::dot(ra, glm::cross(rb, rc)));
  const double den = la * lb * lc + glm::dot(ra, rb) * lc + glm::dot(rb, rc) * la + glm::dot(rc, ra) * lb;
  return 2.0 * std::atan2(num, den);
}

/// The solid angle as SphericalRectangle computed it until 2026-12-17 (a copy, for comparison).
float old_solid_angle(const Vec3& s, const Vec3& ex, const Vec3& ey, const Vec3& o) {
  const float exl = glm::length(ex), eyl = glm::length(ey);
  const Vec3 x = ex / exl, y = ey / eyl;
  Vec3 z = glm::cross(x, y);
  const Vec3 d = s - o;
  float z0 = glm::dot(d, z);
  if (z0 > 0.0f) z0 = -z0;
  const float z0sq = z0 * z0, x0 = glm::dot(d, x), y0 = glm::dot(d, y), x1 = x0 + exl, y1 = y0 + eyl;
  const float y0sq = y0 * y0, y1sq = y1 * y1;
  const float l0 = std::sqrt(z0sq + y0sq), l1 = std::sqrt(z0sq + x1 * x1), l2 = std::sqrt(z0sq + y1sq),
              l3 = std::sqrt(z0sq + x0 * x0);
  const float n0y = z0 / l0, n0z = -y0 / l0, n1x = -z0 / l1, n1z = x1 / l1;
  const float n2y = -z0 / l2, n2z = y1 / l2, n3x = z0 / l3, n3z = -x0 / l3;
  auto angle = [](float ay, float az, float bx, float bz) {
    const float cx = ay * bz, cy = az * bx, cz = bx * ay;
    return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), -(az * bz));
  };
  const float g0 = angle(n0y, n0z, n1x, n1z), g1 = angle(n2y, n2z, n1x, n1z), g2 = angle(n2y, n2z, n3x, n3z),
              g3 = angle(n0y, n0z, n3x, n3z);
  return std::max(0.0f, g0 + g1 - (2.0f * pi - g2 - g3));
}

struct Place {
  std::string name;
  DVec3 o;  // in the rectangle's frame, in units of its size: corner (0,0,0), edges 1.2 x, 0.8 y, normal +z
};

// Relative error allowed of the float solid angle: 2e-6 and, as float's absolute error in a sum
// of angles of order 1 is ~1e-7 rad, 3e-7 sr more (which is what is left of a far light's
// ~1e-5 sr); and no more than the old formula's error plus a tenth of that slack.
constexpr double relative_tolerance = 2e-6, absolute_tolerance = 3e-7;

TEST(SphericalSamplingRectangle, SolidAngleMatchesTheDoubleReferenceAndIsNoWorseThanTheOldFormula) {
  const std::vector<Place> places = {
      {"mid", {0.5, 0.3, 1.0}},           {"near", {0.7, 0.2, 0.03}},         {"nearer", {0.6, 0.4, 2e-3}},
      {"off_corner", {-0.8, -0.6, 0.5}},  {"behind", {0.5, 0.3, -1.0}},       {"distance_5", {0.6, 0.4, 5.0}},
      {"distance_30", {0.6, 0.4, 30.0}},  {"distance_50", {0.6, 0.4, 50.0}},  {"distance_200", {0.6, 0.4, 200.0}},
      {"far_oblique", {40.0, 30.0, 10.0}}, {"far_beyond_y", {0.6, 20.0, 0.5}}, {"grazing", {1.9, 0.5, 0.02}},
      {"grazing_edge_on", {1.5, 0.4, 2e-3}}, {"grazing_far", {30.0, 0.4, 0.1}}, {"corner_above", {0.0, 0.0, 0.05}}};
  struct Frame {
    std::string name;
    DVec3 corner;
    double scale;
  };
  // the rotated rectangle of spherical_sampling_chi2_test.cpp, and a 1000x smaller one far from the origin
  const std::vector<Frame> frames = {{"unit", {0.3, -0.2, 1.0}, 1.0}, {"tiny", {12.0, 5.0, -3.0}, 1e-3}};
  for (const Frame& f : frames) {
    const DVec3 eu = glm::normalize(DVec3(std::cos(0.4), std::sin(0.4), 0.3)) * 1.2 * f.scale;
    const DVec3 ev = glm::normalize(glm::cross(DVec3(0.2, -0.1, 1.0), eu)) * 0.8 * f.scale;
    const DVec3 n = glm::normalize(glm::cross(eu, ev));
    for (const Place& p : places) {
      const DVec3 od = f.corner + (p.o.x * eu / 1.2 + p.o.y * ev / 0.8 + p.o.z * n * f.scale);
      // the reference from the float inputs the code sees
      const Vec3 s(f.corner), ex(eu), ey(ev), o(od);
      const DVec3 sd(s), exd(ex), eyd(ey), o2(o);
      const double ref = triangle_solid_angle(sd, sd + exd, sd + exd + eyd, o2) + triangle_solid_angle(sd, sd + exd + eyd, sd + eyd, o2);
      const double now = SphericalRectangle(s, ex, ey, o).solid_angle, old = old_solid_angle(s, ex, ey, o);
      const double err = std::abs(now - ref) / ref, old_err = std::abs(old - ref) / ref;
      std::printf("%-5s %-16s solid angle %.6e sr: relative error %.2e (old formula %.2e)\n", f.name.c_str(), p.name.c_str(), ref, err,
                  old_err);
      const double slack = absolute_tolerance / ref;
      EXPECT_LE(err, relative_tolerance + slack) << f.name << " " << p.name;
      EXPECT_LE(err, old_err + 0.1 * (relative_tolerance + slack)) << f.name << " " << p.name;
    }
  }
}

// Seen edge-on (within 1e-3 of the rectangle's size from its plane) the solid angle is 0 (the
// light then samples by area), on either side.
TEST(SphericalSamplingRectangle, EdgeOnSolidAngleIsZero) {
  const Vec3 s(0.0f), ex(1.2f, 0.0f, 0.0f), ey(0.0f, 0.8f, 0.0f);
  EXPECT_EQ(SphericalRectangle(s, ex, ey, Vec3(0.5f, 0.3f, 1e-3f)).solid_angle, 0.0f);
  EXPECT_EQ(SphericalRectangle(s, ex, ey, Vec3(1.5f, 0.3f, -1e-3f)).solid_angle, 0.0f);
  EXPECT_EQ(SphericalRectangle(s, ex, ey, Vec3(0.5f, 0.3f, 0.0f)).solid_angle, 0.0f);
  EXPECT_GT(SphericalRectangle(s, ex, ey, Vec3(0.5f, 0.3f, 2e-3f)).solid_angle, 6.0f);
}

}  // namespace
}  // namespace lancer
