// Texture coordinates of the analytic shapes, shared by ray hits (scene) and points chosen on
// area lights (light), so a textured emitter looks the same either way.
#pragma once

#include "lancer/core/math.h"

#include <cmath>

namespace lancer {

/// Texture coordinates of the point of a sphere with unit normal n: u = 1/2 + atan2(n.z, n.x) / 2 pi,
/// v = acos(n.y) / pi (the same for ray hits and for points chosen on a sphere light).
inline Vec2 sphere_uv(const Vec3& n) {
  return Vec2(0.5f + std::atan2(n.z, n.x) * (0.5f * inv_pi), std::acos(glm::clamp(n.y, -1.0f, 1.0f)) * inv_pi);
}
/// Texture coordinates of a disk point at `offset` from the centre, in the disk's frame (t, b) =
/// orthonormal_basis(normal): u = distance / radius, v = angle / 2 pi in [0, 1).
inline Vec2 disk_uv(const Vec3& offset, const Vec3& t, const Vec3& b, float radius) {
  const float phi = std::atan2(glm::dot(offset, b), glm::dot(offset, t));
  return Vec2(glm::length(offset) / radius, phi < 0.0f ? phi * (0.5f * inv_pi) + 1.0f : phi * (0.5f * inv_pi));
}

}  // namespace lancer
