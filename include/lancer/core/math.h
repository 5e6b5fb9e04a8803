// GLM aliases and the few vector helpers every stage uses (render space is float, loading is double).
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>

namespace lancer {

using Vec2 = glm::vec2;
using Vec3 = glm::vec3;
using Vec4 = glm::vec4;
using Mat3 = glm::mat3;
using Mat4 = glm::mat4;
using DVec3 = glm::dvec3;
using DMat4 = glm::dmat4;

constexpr float pi = 3.14159265358979323846f;
constexpr float inv_pi = 1.0f / pi;

inline float max_component(const Vec3& v) { return glm::max(v.x, glm::max(v.y, v.z)); }

inline bool is_finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Builds an orthonormal basis (t, b) around unit n (Duff et al. 2017, branchless).
inline void orthonormal_basis(const Vec3& n, Vec3& t, Vec3& b) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float c = n.x * n.y * a;
  t = Vec3(1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x);
  b = Vec3(c, sign + n.y * n.y * a, -n.y);
}

}  // namespace lancer
