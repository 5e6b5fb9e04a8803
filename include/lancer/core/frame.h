// An orthonormal frame around a normal: the local shading frame in which BSDFs work (n = +z).
#pragma once

#include "lancer/core/math.h"

namespace lancer {

struct Frame {
  Vec3 t{1.0f, 0.0f, 0.0f}, b{0.0f, 1.0f, 0.0f}, n{0.0f, 0.0f, 1.0f};
  Frame() = default;
  explicit Frame(const Vec3& normal) : n(normal) { orthonormal_basis(n, t, b); }
  Vec3 to_local(const Vec3& v) const { return Vec3(glm::dot(v, t), glm::dot(v, b), glm::dot(v, n)); }
  Vec3 to_world(const Vec3& v) const { return v.x * t + v.y * b + v.z * n; }
};

}  // namespace lancer
