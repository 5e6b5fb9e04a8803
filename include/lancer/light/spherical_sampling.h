// Sampling directions uniformly in the solid angle of a rectangle (Urena, Fajardo & King,
// "An Area-Preserving Parametrization for Spherical Rectangles", EGSR 2013), a triangle (Arvo,
// "Stratified Sampling of Spherical Triangles", SIGGRAPH 1995) and a sphere (a cone).
#pragma once

#include "lancer/core/math.h"

namespace lancer {

/// The spherical rectangle of corner s, orthogonal edges ex, ey, seen from o.
struct SphericalRectangle {
  Vec3 o, x, y, z;
  float z0, z0sq, x0, y0, y0sq, x1, y1, y1sq, b0, b1, b0sq, k;
  float solid_angle = 0.0f;  // 0 when o is within 1e-3 of the rectangle's size from its plane,
                             // where float cannot resolve it (sample by area there)
  float ex_length = 0.0f, ey_length = 0.0f;

  SphericalRectangle(const Vec3& s, const Vec3& ex, const Vec3& ey, const Vec3& o);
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
