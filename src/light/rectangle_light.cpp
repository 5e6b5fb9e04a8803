// Rectangle lights.
#include "lancer/light/rectangle_light.h"

#include "lancer/core/float_bits.h"
#include "lancer/light/auto_light_sampling.h"
#include "lancer/light/spherical_sampling.h"
#include "light/area_sampling.h"

namespace lancer {

void prepare(RectangleLight& l) {
  const Vec3 c = glm::cross(l.edge_u, l.edge_v);
  l.area = glm::length(c);
  l.normal = l.area > 0.0f ? c / l.area : Vec3(0.0f, 0.0f, 1.0f);
  l.frame = RectangleFrame(l.edge_u, l.edge_v);
}

Vec2 rectangle_uv(const RectangleLight& l, const Vec2& ab) {
  // (s, t) along the mesh's edges p1 - p0 and p3 - p0
  const float s = l.swapped ? ab.y : ab.x, t = l.swapped ? ab.x : ab.y;
  if (s >= t) return (1.0f - s) * l.uv[0] + (s - t) * l.uv[1] + t * l.uv[2];  // triangle 0-1-2
  return (1.0f - t) * l.uv[0] + s * l.uv[2] + (t - s) * l.uv[3];              // triangle 0-2-3
}

LightSample sample(const RectangleLight& l, const std::vector<Texture>& textures, const Vec3& x, const Vec2& u,
                   LightSampling strategy) {
  LightSample s;
  strategy = strategy_at(l, x, strategy);
  const bool facing = glm::dot(x - l.corner, l.normal) > 0.0f;
  if (!facing && !l.emission.two_sided) return s;
  Vec2 ab = u;
  float pdf_area = 1.0f / l.area;
  if (strategy == LightSampling::SolidAngle) {
    const SphericalRectangle sr(l.corner, l.frame, x);
    if (sr.solid_angle > min_spherical_solid_angle) {
      ab = sr.sample(u.x, u.y);
      s.pdf = 1.0f / sr.solid_angle;
      pdf_area = 0.0f;
    }
  }
  s.p = l.corner + ab.x * l.edge_u + ab.y * l.edge_v;
  s.p_error = gamma_bound(5) * (glm::abs(l.corner) + glm::abs(ab.x * l.edge_u) + glm::abs(ab.y * l.edge_v));
  s.n = l.normal;
  s.radiance = emitted_radiance(l.emission, textures, rectangle_uv(l, ab));
  if (!finish_area_sample(s, x, pdf_area, l.emission.two_sided)) return LightSample{};
  return s;
}

float pdf(const RectangleLight& l, const Vec3& x, const LightHit& y, LightSampling strategy) {
  const float g = area_to_solid_angle(x, y.p, y.n, l.emission.two_sided);
  if (!(g > 0.0f)) return 0.0f;
  if (strategy_at(l, x, strategy) == LightSampling::SolidAngle) {
    const SphericalRectangle sr(l.corner, l.frame, x);
    if (sr.solid_angle > min_spherical_solid_angle) return 1.0f / sr.solid_angle;
  }
  return g / l.area;
}

bool intersect(const RectangleLight& l, const Vec3& x, const Vec3& wi, LightHit& hit) {
  Vec3 p;
  if (!ray_plane(x, wi, l.corner, l.normal, p)) return false;
  const Vec3 d = p - l.corner;
  const float a = glm::dot(d, l.edge_u) / glm::dot(l.edge_u, l.edge_u), b = glm::dot(d, l.edge_v) / glm::dot(l.edge_v, l.edge_v);
  if (a < 0.0f || a > 1.0f || b < 0.0f || b > 1.0f) return false;
  hit.p = p;
  hit.n = l.normal;
  return true;
}

}  // namespace lancer
