// Spawning secondary rays without self-intersection: origins pushed past the hit point's
// floating-point error bound along the geometric normal (pbrt-v3 3.9.5; Wächter & Binder 2019),
// or, for comparison, by a fixed epsilon in scene units.
#pragma once

#include "lancer/core/float_bits.h"
#include "lancer/core/ray.h"
#include "lancer/scene/interaction.h"

namespace lancer {

/// How ray origins leave surfaces: fixed_epsilon = 0 uses the error bounds.
struct OffsetPolicy {
  float fixed_epsilon = 0.0f;
};

/// Origin for a ray leaving p towards w (either side of ng).
inline Vec3 offset_ray_origin(const SurfaceInteraction& si, const Vec3& w, const OffsetPolicy& policy) {
  const bool outward = glm::dot(w, si.ng) >= 0.0f;
  if (policy.fixed_epsilon > 0.0f) return si.p + (outward ? policy.fixed_epsilon : -policy.fixed_epsilon) * si.ng;
  const float d = glm::dot(glm::abs(si.ng), si.p_error);
  const Vec3 offset = (outward ? d : -d) * si.ng;
  Vec3 po = si.p + offset;
  for (int i = 0; i < 3; ++i) {
    if (offset[i] > 0.0f) po[i] = next_float_up(po[i]);
    else if (offset[i] < 0.0f) po[i] = next_float_down(po[i]);
  }
  return po;
}

/// A ray leaving the surface in direction w (unit).
inline Ray spawn_ray(const SurfaceInteraction& si, const Vec3& w, const OffsetPolicy& policy) {
  Ray r;
  r.o = offset_ray_origin(si, w, policy);
  r.d = w;
  r.time = si.time;
  return r;
}

/// A shadow ray from the surface to a point; it stops short of the point by a relative bound
/// (a few ulps of the segment), or by fixed_epsilon in scene units.
inline Ray spawn_ray_to(const SurfaceInteraction& si, const Vec3& target, const OffsetPolicy& policy) {
  Ray r;
  r.o = offset_ray_origin(si, target - si.p, policy);
  r.d = target - r.o;
  r.time = si.time;
  if (policy.fixed_epsilon > 0.0f) {
    r.tmax = 1.0f - policy.fixed_epsilon / glm::length(r.d);
  } else {
    r.tmax = 1.0f - gamma_bound(8);
  }
  return r;
}

}  // namespace lancer
