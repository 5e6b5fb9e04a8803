// Sphere lights: cone sampling from outside (a direction in the cone, then its nearest
// intersection), area sampling otherwise.
#include "lancer/light/sphere_light.h"

#include "lancer/core/float_bits.h"
#include "lancer/light/spherical_sampling.h"
#include "lancer/texture/shape_uv.h"
#include "light/area_sampling.h"

#include <algorithm>

namespace lancer {
namespace {

Vec3 uniform_sphere(const Vec2& u) {
  const float z = 1.0f - 2.0f * u.x, r = std::sqrt(std::max(0.0f, 1.0f - z * z)), phi = 2.0f * pi * u.y;
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

void set_point(const SphereLight& l, const std::vector<Texture>& textures, const Vec3& n, LightSample& s) {
  s.n = n;
  s.p = l.center + l.radius * n;
  s.p_error = gamma_bound(5) * glm::abs(l.radius * n) + gamma_bound(2) * glm::abs(s.p);
  s.radiance = emitted_radiance(l.emission, textures, sphere_uv(n));
}

}  // namespace

void prepare(SphereLight& l) { l.area = 4.0f * pi * l.radius * l.radius; }

LightSample sample(const SphereLight& l, const std::vector<Texture>& textures, const Vec3& x, const Vec2& u, LightSampling strategy) {
  LightSample s;
  const float one_minus_cos = strategy != LightSampling::Area ? sphere_cone_one_minus_cos(l.center, l.radius, x) : 0.0f;
  if (one_minus_cos > 0.0f) {
    const Vec3 axis = glm::normalize(l.center - x);
    Vec3 t, b;
    orthonormal_basis(axis, t, b);
    const float omc = u.x * one_minus_cos;  // 1 - cos(theta) of the sample
    const float sin_t = std::sqrt(std::max(0.0f, omc * (2.0f - omc))), cos_t = 1.0f - omc;
    const float phi = 2.0f * pi * u.y;
    const Vec3 w = cos_t * axis + sin_t * (std::cos(phi) * t + std::sin(phi) * b);
    const Vec3 f = x - l.center;
    const float bq = glm::dot(f, w);
    const Vec3 perp = f - bq * w;
    const float disc = l.radius * l.radius - glm::dot(perp, perp);
    const float q = -(bq + std::copysign(std::sqrt(std::max(0.0f, disc)), bq));
    const float c = glm::dot(f, f) - l.radius * l.radius;
    const float t0 = std::min(c / q, q);  // nearer root (both positive from outside)
    set_point(l, textures, glm::normalize(x + std::max(t0, 0.0f) * w - l.center), s);
    s.pdf = 1.0f / (2.0f * pi * one_minus_cos);
    if (!finish_area_sample(s, x, 0.0f, l.emission.two_sided)) return LightSample{};
    s.wi = w;  // the sampled direction itself (the point is its projection)
    return s;
  }
  set_point(l, textures, uniform_sphere(u), s);
  if (!finish_area_sample(s, x, 1.0f / l.area, l.emission.two_sided)) return LightSample{};
  return s;
}

float pdf(const SphereLight& l, const Vec3& x, const LightHit& y, LightSampling strategy) {
  const float g = area_to_solid_angle(x, y.p, y.n, l.emission.two_sided);
  if (!(g > 0.0f)) return 0.0f;
  const float omc = strategy != LightSampling::Area ? sphere_cone_one_minus_cos(l.center, l.radius, x) : 0.0f;
  return omc > 0.0f ? 1.0f / (2.0f * pi * omc) : g / l.area;
}

bool intersect(const SphereLight& l, const Vec3& x, const Vec3& wi, LightHit& hit) {
  // the discriminant from the ray's distance to the centre (no cancellation from far away)
  const Vec3 f = x - l.center;
  const float b = glm::dot(f, wi);
  const Vec3 perp = f - b * wi;
  const float disc = l.radius * l.radius - glm::dot(perp, perp);
  if (disc < 0.0f) return false;
  const float q = -(b + std::copysign(std::sqrt(disc), b));
  const float c = glm::dot(f, f) - l.radius * l.radius;
  float t0 = c / q, t1 = q;
  if (t0 > t1) std::swap(t0, t1);
  const float t = t0 > 0.0f ? t0 : t1;  // from inside: the far side
  if (!(t > 0.0f)) return false;
  hit.p = x + t * wi;
  hit.n = glm::normalize(hit.p - l.center);
  return true;
}

}  // namespace lancer
