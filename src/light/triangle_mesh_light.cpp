// Triangle mesh lights.
#include "lancer/light/triangle_mesh_light.h"

#include "lancer/core/float_bits.h"
#include "lancer/light/auto_light_sampling.h"
#include "lancer/light/spherical_sampling.h"
#include "light/area_sampling.h"

#include <algorithm>

namespace lancer {

void prepare(TriangleMeshLight& l) {
  l.area = 0.0f;
  l.cdf.clear();
  for (EmitterTriangle& t : l.triangles) {
    const Vec3 c = glm::cross(t.p1 - t.p0, t.p2 - t.p0);
    t.area = 0.5f * glm::length(c);
    l.area += t.area;
    l.cdf.push_back(l.area);
  }
  for (float& c : l.cdf) c /= l.area;
}

LightSample sample(const TriangleMeshLight& l, const std::vector<Texture>& textures, const Vec3& x, const Vec2& u,
                   float u_pick, LightSampling strategy) {
  LightSample s;
  const auto it = std::upper_bound(l.cdf.begin(), l.cdf.end(), u_pick);
  const EmitterTriangle& t = l.triangles[std::min(size_t(it - l.cdf.begin()), l.triangles.size() - 1)];
  if (!(t.area > 0.0f)) return s;
  const float pick = t.area / l.area;
  if (glm::dot(x - t.p0, t.n) <= 0.0f && !l.emission.two_sided) return s;
  float b1, b2, solid_angle = 0.0f;
  if (strategy_at(t, x, strategy) == LightSampling::SolidAngle) solid_angle = spherical_triangle_solid_angle(t.p0, t.p1, t.p2, x);
  if (use_spherical_triangle(t.p0, t.p1, t.p2, x, solid_angle)) {
    // the direction, then where it meets the triangle's plane, as barycentrics
    const Vec3 w = sample_spherical_triangle(t.p0, t.p1, t.p2, x, u.x, u.y);
    const Vec3 e1 = t.p1 - t.p0, e2 = t.p2 - t.p0, s0 = x - t.p0;
    const Vec3 pv = glm::cross(w, e2);
    const float det = glm::dot(e1, pv);
    if (det == 0.0f) return s;
    b1 = std::clamp(glm::dot(s0, pv) / det, 0.0f, 1.0f);
    const Vec3 qv = glm::cross(s0, e1);
    b2 = std::clamp(glm::dot(w, qv) / det, 0.0f, 1.0f - b1);
  } else {
    const float su = std::sqrt(u.x);
    b1 = 1.0f - su;
    b2 = u.y * su;
    solid_angle = 0.0f;
  }
  const float b0 = 1.0f - b1 - b2;
  s.p = b0 * t.p0 + b1 * t.p1 + b2 * t.p2;
  s.p_error = gamma_bound(7) * (glm::abs(b0 * t.p0) + glm::abs(b1 * t.p1) + glm::abs(b2 * t.p2));
  s.n = t.n;
  s.radiance = emitted_radiance(l.emission, textures, b0 * t.uv0 + b1 * t.uv1 + b2 * t.uv2);
  if (solid_angle > 0.0f) s.pdf = pick / solid_angle;
  if (!finish_area_sample(s, x, solid_angle > 0.0f ? 0.0f : pick / t.area, l.emission.two_sided)) return LightSample{};
  return s;
}

float pdf(const TriangleMeshLight& l, const Vec3& x, const LightHit& y, LightSampling strategy) {
  if (y.primitive >= l.triangles.size()) return 0.0f;
  const EmitterTriangle& t = l.triangles[y.primitive];
  if (!(t.area > 0.0f)) return 0.0f;
  const float g = area_to_solid_angle(x, y.p, y.n, l.emission.two_sided);
  if (!(g > 0.0f)) return 0.0f;
  const float pick = t.area / l.area;
  if (strategy_at(t, x, strategy) == LightSampling::SolidAngle) {
    const float omega = spherical_triangle_solid_angle(t.p0, t.p1, t.p2, x);
    if (use_spherical_triangle(t.p0, t.p1, t.p2, x, omega)) return pick / omega;
  }
  return pick / t.area * g;
}

bool intersect(const TriangleMeshLight& l, const Vec3& x, const Vec3& wi, LightHit& hit) {
  float best = std::numeric_limits<float>::infinity();
  for (size_t i = 0; i < l.triangles.size(); ++i) {
    // Moller-Trumbore
    const EmitterTriangle& t = l.triangles[i];
    const Vec3 e1 = t.p1 - t.p0, e2 = t.p2 - t.p0, pv = glm::cross(wi, e2);
    const float det = glm::dot(e1, pv);
    if (det == 0.0f) continue;
    const Vec3 s0 = x - t.p0;
    const float b1 = glm::dot(s0, pv) / det;
    const Vec3 qv = glm::cross(s0, e1);
    const float b2 = glm::dot(wi, qv) / det, d = glm::dot(e2, qv) / det;
    if (b1 < 0.0f || b2 < 0.0f || b1 + b2 > 1.0f || !(d > 0.0f) || d >= best) continue;
    best = d;
    hit.p = x + d * wi;
    hit.n = t.n;
    hit.primitive = uint32_t(i);
  }
  return std::isfinite(best);
}

}  // namespace lancer
