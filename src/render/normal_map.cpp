// Normal mapping.
#include "lancer/render/normal_map.h"

namespace lancer {

void apply_normal_map(const Texture& map, const Vec2& uv, float scale, SurfaceInteraction& si) {
  if (si.tangent.w == 0.0f) return;
  const Vec4 texel = eval_texture(map, uv);
  Vec3 tn(2.0f * texel.x - 1.0f, 2.0f * texel.y - 1.0f, 2.0f * texel.z - 1.0f);
  tn.x *= scale;
  tn.y *= scale;
  // Gram-Schmidt: a tangent orthogonal to the interpolated normal
  Vec3 t = Vec3(si.tangent) - si.ns * glm::dot(si.ns, Vec3(si.tangent));
  const float tl = glm::length(t);
  if (!(tl > 0.0f)) return;
  t /= tl;
  const Vec3 b = si.tangent.w * glm::cross(si.ns, t);
  Vec3 n = tn.x * t + tn.y * b + tn.z * si.ns;
  const float nl = glm::length(n);
  if (!(nl > 0.0f)) return;
  n /= nl;
  if (glm::dot(n, si.ng) < 0.0f) n = glm::normalize(n - 1.0001f * glm::dot(n, si.ng) * si.ng);
  si.ns = n;
}

}  // namespace lancer
