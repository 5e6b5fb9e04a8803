// Solid-angle sampling of rectangles, triangles and spheres.
#include "lancer/light/spherical_sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lancer {

RectangleFrame::RectangleFrame(const Vec3& ex, const Vec3& ey) : ex_length(glm::length(ex)), ey_length(glm::length(ey)) {
  x = ex / ex_length;
  y = ey / ey_length;
  z = glm::cross(x, y);
}

SphericalRectangle::SphericalRectangle(const Vec3& s, const Vec3& ex, const Vec3& ey, const Vec3& o)
    : SphericalRectangle(s, RectangleFrame(ex, ey), o) {}

SphericalRectangle::SphericalRectangle(const Vec3& s, const RectangleFrame& f, const Vec3& o)
    : ex_length(f.ex_length), ey_length(f.ey_length) {
  const Vec3 d = s - o;
  z0 = -std::abs(glm::dot(d, f.z));  // the z axis points away from the rectangle
  z0sq = z0 * z0;
  x0 = glm::dot(d, f.x);
  y0 = glm::dot(d, f.y);
  x1 = x0 + ex_length;
  y1 = y0 + ey_length;
  y0sq = y0 * y0;
  y1sq = y1 * y1;
  // the inner normals of the four great-circle edges n0..n3 (Urena et al. 2013, section 3.1) are,
  // for the axis-aligned rectangle, n0 ~ (0, z0, -y0), n1 ~ (-z0, 0, x1), n2 ~ (0, -z0, y1),
  // n3 ~ (z0, 0, -x0), and the angle g between two at the vertex (x, y, z0) is
  // atan2(|n x n'|, -n . n') = atan2(|z0| r, +-x y), r = |(x, y, z0)|: the angle of the complex
  // number (+-t + i |z0|) r, t = x y / r. A sum of two angles is the angle of the product; taken
  // minus pi, A = g0 + g1 - pi and B = g2 + g3 - pi lie in (-pi, pi) away from atan2's cut where
  // they are small (a small or far light), and the solid angle g0 + g1 + g2 + g3 - 2 pi is A + B
  // (the classical sum of atan(x y / (z0 r)) over the corners, two corners per atan2)
  const float az = -z0, az2 = z0sq;  // |z0|, z0 <= 0
  const float t0 = x1 * y0 / std::sqrt(x1 * x1 + y0sq + z0sq), t1 = x1 * y1 / std::sqrt(x1 * x1 + y1sq + z0sq),
              t2 = x0 * y1 / std::sqrt(x0 * x0 + y1sq + z0sq), t3 = x0 * y0 / std::sqrt(x0 * x0 + y0sq + z0sq);
  const float a = std::atan2(az * (t1 - t0), t0 * t1 + az2), b = std::atan2(az * (t3 - t2), t2 * t3 + az2);
  const float l0sq = z0sq + y0sq;
  b0 = -y0 / std::sqrt(l0sq);  // n0z and n2z of the unit normals
  b1 = y1 / std::sqrt(z0sq + y1sq);
  one_minus_b0sq = z0sq / l0sq;
  g23 = b;
  solid_angle = std::max(0.0f, a + b);
  // seen nearly edge-on the solid angle is a small difference of angles near 2 pi: no digits
  // are left in it, and the light is then as well sampled by area (solid_angle 0 says so)
  if (std::abs(z0) < 1e-3f * std::max(ex_length, ey_length)) solid_angle = 0.0f;
}

Vec2 SphericalRectangle::sample(float u, float v) const {
  // 1. the x coordinate from the sub-area u * S: Urena et al.'s au = u S + k is pi + phi, so
  // cos au = -cos phi and sin au = -sin phi, with phi small for a small light (no rounding to pi)
  const float phi = u * solid_angle - g23;
  const float fu = (std::cos(phi) * b0 + b1) / std::sin(phi);
  // cu = sign(fu) / sqrt(fu^2 + b0^2) and xu = -cu z0 / sqrt(1 - cu^2) = sign(fu) |z0| / sqrt(q),
  // q = fu^2 + b0^2 - 1 = fu^2 - z0^2 / (z0^2 + y0^2) (no 1 - cu^2 of a cu rounded near 1)
  const float q = fu * fu - one_minus_b0sq;
  float xu = q > 0.0f ? std::copysign(z0, fu) / std::sqrt(q) : std::copysign(std::numeric_limits<float>::infinity(), fu);
  xu = std::clamp(xu, x0, x1);
  // 2. the y coordinate, linear in h = y / |(xu, y, z0)|
  const float dsq = xu * xu + z0sq;
  const float h0 = y0 / std::sqrt(dsq + y0sq), h1 = y1 / std::sqrt(dsq + y1sq);
  const float hv = h0 + v * (h1 - h0), hv2 = hv * hv;
  const float yv = hv2 < 1.0f - 1e-6f ? hv * std::sqrt(dsq / (1.0f - hv2)) : y1;
  return Vec2(std::clamp((xu - x0) / ex_length, 0.0f, 1.0f), std::clamp((yv - y0) / ey_length, 0.0f, 1.0f));
}

float spherical_triangle_solid_angle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& o) {
  const Vec3 ra = glm::normalize(a - o), rb = glm::normalize(b - o), rc = glm::normalize(c - o);
  const float num = std::abs(glm::dot(ra, glm::cross(rb, rc)));
  const float den = 1.0f + glm::dot(ra, rb) + glm::dot(rb, rc) + glm::dot(rc, ra);
  return 2.0f * std::atan2(num, den);
}

Vec3 sample_spherical_triangle(const Vec3& pa, const Vec3& pb, const Vec3& pc, const Vec3& o, float u1, float u2) {
  const Vec3 a = glm::normalize(pa - o), b = glm::normalize(pb - o), c = glm::normalize(pc - o);
  // angles at the vertices, between the great arcs meeting there
  auto angle = [](const Vec3& v, const Vec3& p, const Vec3& q) {
    Vec3 n1 = glm::cross(v, p), n2 = glm::cross(v, q);
    const float l1 = glm::length(n1), l2 = glm::length(n2);
    if (l1 == 0.0f || l2 == 0.0f) return 0.0f;
    return std::acos(std::clamp(glm::dot(n1 / l1, n2 / l2), -1.0f, 1.0f));
  };
  const float alpha = angle(a, b, c), beta = angle(b, c, a), gamma = angle(c, a, b);
  const float area = alpha + beta + gamma - pi;
  // Arvo: pick the sub-triangle of area u1 * area, then a point along its edge
  const float sub = u1 * area;
  const float s = std::sin(sub - alpha), t = std::cos(sub - alpha);
  const float uu = t - std::cos(alpha);
  const float vv = s + std::sin(alpha) * glm::dot(a, b);
  const float denom = (vv * s + uu * t) * std::sin(alpha);
  float q = denom != 0.0f ? ((vv * t - uu * s) * std::cos(alpha) - vv) / denom : 1.0f;
  q = std::clamp(q, -1.0f, 1.0f);
  Vec3 ca = c - glm::dot(c, a) * a;
  const float cal = glm::length(ca);
  ca = cal > 0.0f ? ca / cal : Vec3(0.0f);
  const Vec3 c_hat = q * a + std::sqrt(std::max(0.0f, 1.0f - q * q)) * ca;
  const float z = 1.0f - u2 * (1.0f - glm::dot(c_hat, b));
  Vec3 cb = c_hat - glm::dot(c_hat, b) * b;
  const float cbl = glm::length(cb);
  cb = cbl > 0.0f ? cb / cbl : Vec3(0.0f);
  return glm::normalize(z * b + std::sqrt(std::max(0.0f, 1.0f - z * z)) * cb);
}

bool use_spherical_triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& o, float omega) {
  if (!(omega > 2e-3f)) return false;
  const Vec3 n = glm::cross(b - a, c - a);
  const float len = glm::length(n);  // twice the area
  return len > 0.0f && std::abs(glm::dot(o - a, n)) / len > 1e-2f * std::sqrt(0.5f * len);
}

float sphere_cone_one_minus_cos(const Vec3& c, float r, const Vec3& o) {
  const float d2 = glm::dot(c - o, c - o);
  const float sin2 = r * r / d2;
  if (!(sin2 < 1.0f)) return 0.0f;
  // 1 - cos = sin^2 / (1 + cos)
  return sin2 / (1.0f + std::sqrt(1.0f - sin2));
}

}  // namespace lancer
