// Sampling directions uniformly in the solid angle of a rectangle (Urena, Fajardo & King,
// "An Area-Preserving Parametrization for Spherical Rectangles", EGSR 2013), a triangle (Arvo,
// "Stratified Sampling of Spherical Triangles", SIGGRAPH 1995) and a sphere (a cone).
#pragma once

#include "lancer/core/math.h"

namespace lancer {

/// The frame of a rectangle with orthogonal edges ex, ey: unit edges x, y, z = x cross y and the
/// edge lengths; it does not depend on the point the rectangle is seen from (a light keeps one).
struct RectangleFrame {
  Vec3 x{1.0f, 0.0f, 0.0f}, y{0.0f, 1.0f, 0.0f}, z{0.0f, 0.0f, 1.0f};
  float ex_length = 1.0f, ey_length = 1.0f;

  RectangleFrame() = default;
  RectangleFrame(const Vec3& ex, const Vec3& ey);
};

/// The spherical rectangle of corner s, orthogonal edges ex, ey, seen from o.
struct SphericalRectangle {
  float z0, z0sq, x0, y0, y0sq, x1, y1, y1sq, b0, b1;
  float one_minus_b0sq;  // z0^2 / (z0^2 + y0^2)
  float g23 = 0.0f;  // the angles at the x0 corners, summed, minus pi (pi - k in Urena et al.)
  float solid_angle = 0.0f;  // 0 when o is within 1e-3 of the rectangle's size from its plane,
                             // where float cannot resolve it (sample by area there)
  float ex_length = 0.0f, ey_length = 0.0f;

  SphericalRectangle(const Vec3& s, const Vec3& ex, const Vec3& ey, const Vec3& o);
  SphericalRectangle(const Vec3& s, const RectangleFrame& frame, const Vec3& o);
  /// Rectangle coordinates (a, b) in [0,1]^2 of the point seen in the sampled direction.
  Vec2 sample(float u, float v) const;
};

/// Solid angle of the triangle (a, b, c) seen from o (Van Oosterom & Strackee 1983).
float spherical_triangle_solid_angle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& o);

/// A unit direction from o uniformly distributed in the solid angle of triangle (a, b, c); float
/// precision holds above ~2e-3 sr and away from the triangle's plane (triangle lights sample by
/// area elsewhere: use_spherical_triangle).
Vec3 sample_spherical_triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& o, float u, float v);

/// Whether a triangle light samples its solid angle from o (omega = its solid angle): above
/// 2e-3 sr and not within 1e-2 of the triangle's size from its plane, where Arvo's construction
/// loses its digits in float (tests/light/spherical_sampling_chi2_test.cpp measures it).
bool use_spherical_triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& o, float omega);

/// 1 - cos of the half-angle of the cone a sphere (centre c, radius r) subtends from o, computed
/// without cancellation; 0 when o is inside.
float sphere_cone_one_minus_cos(const Vec3& c, float r, const Vec3& o);

}  // namespace lancer
