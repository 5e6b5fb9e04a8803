// Disk lights.
#include "lancer/light/disk_light.h"

#include "lancer/core/float_bits.h"
#include "lancer/texture/shape_uv.h"
#include "light/area_sampling.h"

namespace lancer {

void prepare(DiskLight& l) {
  l.area = pi * l.radius * l.radius;
  orthonormal_basis(l.normal, l.tangent, l.bitangent);
}

LightSample sample(const DiskLight& l, const std::vector<Texture>& textures, const Vec3& x, const Vec2& u, LightSampling) {
  LightSample s;
  if (glm::dot(x - l.center, l.normal) <= 0.0f && !l.emission.two_sided) return s;
  const float r = l.radius * std::sqrt(u.x), phi = 2.0f * pi * u.y;
  const Vec3 offset = r * std::cos(phi) * l.tangent + r * std::sin(phi) * l.bitangent;
  s.p = l.center + offset;
  s.p_error = gamma_bound(6) * (glm::abs(l.center) + Vec3(l.radius));
  s.n = l.normal;
  s.radiance = emitted_radiance(l.emission, textures, disk_uv(offset, l.tangent, l.bitangent, l.radius));
  if (!finish_area_sample(s, x, 1.0f / l.area, l.emission.two_sided)) return LightSample{};
  return s;
}

float pdf(const DiskLight& l, const Vec3& x, const LightHit& y, LightSampling) {
  return area_to_solid_angle(x, y.p, y.n, l.emission.two_sided) / l.area;
}

bool intersect(const DiskLight& l, const Vec3& x, const Vec3& wi, LightHit& hit) {
  Vec3 p;
  if (!ray_plane(x, wi, l.center, l.normal, p)) return false;
  const Vec3 d = p - l.center;
  if (glm::dot(d, d) > l.radius * l.radius) return false;
  hit.p = p;
  hit.n = l.normal;
  return true;
}

}  // namespace lancer
