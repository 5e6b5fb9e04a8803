// Auto light sampling: the nearest and farthest points of a rectangle or triangle seen from a point.
#include "lancer/light/auto_light_sampling.h"

#include <algorithm>
#include <cmath>

namespace lancer {

LightSampling auto_light_sampling(float d_min2, float d_max2) {
  // (d_max / d_min)^3 >= ratio, on squared distances
  static const float squared_ratio = std::cbrt(auto_jacobian_ratio * auto_jacobian_ratio);
  return d_max2 >= squared_ratio * d_min2 ? LightSampling::SolidAngle : LightSampling::Area;
}

LightSampling strategy_at(const RectangleLight& l, const Vec3& x, LightSampling strategy) {
  if (strategy != LightSampling::Auto) return strategy;
  // nearest point: x projected onto the rectangle, clamped to it; farthest: a corner
  const Vec3 d = x - l.corner;
  const float a = std::clamp(glm::dot(d, l.edge_u) / glm::dot(l.edge_u, l.edge_u), 0.0f, 1.0f);
  const float b = std::clamp(glm::dot(d, l.edge_v) / glm::dot(l.edge_v, l.edge_v), 0.0f, 1.0f);
  const Vec3 near = d - a * l.edge_u - b * l.edge_v;
  float d_max2 = 0.0f;
  for (const Vec3& c : {d, d - l.edge_u, d - l.edge_v, d - l.edge_u - l.edge_v}) d_max2 = std::max(d_max2, glm::dot(c, c));
  return auto_light_sampling(glm::dot(near, near), d_max2);
}

LightSampling strategy_at(const EmitterTriangle& t, const Vec3& x, LightSampling strategy) {
  if (strategy != LightSampling::Auto) return strategy;
  // farthest point: a vertex; nearest: the foot of the perpendicular when it falls inside the
  // triangle, else a vertex (an edge point may be nearer: that can only make the ratio smaller)
  const Vec3 e1 = t.p1 - t.p0, e2 = t.p2 - t.p0, d = x - t.p0;
  const float d0 = glm::dot(d, d), d1 = glm::dot(x - t.p1, x - t.p1), d2 = glm::dot(x - t.p2, x - t.p2);
  float d_min2 = std::min({d0, d1, d2});
  const float h = glm::dot(d, t.n);
  const float e11 = glm::dot(e1, e1), e12 = glm::dot(e1, e2), e22 = glm::dot(e2, e2), det = e11 * e22 - e12 * e12;
  if (det > 0.0f) {
    const float r1 = glm::dot(d, e1), r2 = glm::dot(d, e2);
    const float b1 = (e22 * r1 - e12 * r2) / det, b2 = (e11 * r2 - e12 * r1) / det;
    if (b1 >= 0.0f && b2 >= 0.0f && b1 + b2 <= 1.0f) d_min2 = h * h;
  }
  return auto_light_sampling(d_min2, std::max({d0, d1, d2}));
}

}  // namespace lancer
