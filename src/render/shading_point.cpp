// Shading points and normal mapping.
#include "lancer/render/shading_point.h"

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
  if (!(nl > 0.0f) || !std::isfinite(nl)) return;
  n /= nl;
  if (glm::dot(n, si.ng) < 0.0f) n = glm::normalize(n - 1.0001f * glm::dot(n, si.ng) * si.ng);
  if (is_finite(n)) si.ns = n;
}

ShadingPoint make_shading_point(const SurfaceInteraction& si, const Vec3& wo, const Material& m,
                                const std::vector<Texture>& textures, bool terminator_fix) {
  ShadingPoint sp;
  sp.si = si;
  sp.wo = wo;
  if (m.normal_texture >= 0) apply_normal_map(textures[size_t(m.normal_texture)], si.uv_of(m.normal_uv), m.normal_scale, sp.si);
  sp.front = glm::dot(si.ng, wo) > 0.0f;
  sp.ng = sp.front ? sp.si.ng : -sp.si.ng;
  sp.ns = sp.front ? sp.si.ns : -sp.si.ns;
  // with bumped or interpolated normals wo may be below ns: the frame falls back to ng, and
  // light and lobe samples are both evaluated in it
  sp.frame = Frame(glm::dot(sp.ns, wo) > 1e-4f ? sp.ns : sp.ng);
  // the lift is towards the smooth surface the front's normals describe: only the front has it
  sp.p_shadow = terminator_fix && sp.front ? si.p_shadow : si.p;
  return sp;
}

}  // namespace lancer
