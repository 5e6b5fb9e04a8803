// Specular optics: mirror reflection, Snell refraction with total internal reflection, Fresnel.
#pragma once

#include "lancer/core/color.h"
#include "lancer/core/math.h"

#include <algorithm>
#include <cmath>

namespace lancer {

/// R = 2(V.N)N - V, with V = wo pointing away from the surface.
inline Vec3 reflect(const Vec3& wo, const Vec3& n) { return 2.0f * glm::dot(wo, n) * n - wo; }

/// Refracts wo (unit, pointing away from the surface, on n's side) with eta = eta_i / eta_t:
/// T = N(eta cos1 - cos2) - eta V. Returns false on total internal reflection, that is when
/// 1 - eta^2 (1 - cos1^2) < 0. cos_t receives cos2 (>= 0).
inline bool refract(const Vec3& wo, const Vec3& n, float eta, Vec3& wt, float& cos_t) {
  const float cos_i = glm::dot(n, wo);
  const float k = 1.0f - eta * eta * std::max(0.0f, 1.0f - cos_i * cos_i);
  if (k < 0.0f) return false;
  cos_t = std::sqrt(k);
  wt = n * (eta * cos_i - cos_t) - eta * wo;
  return true;
}

/// Exact unpolarised Fresnel reflectance of a smooth dielectric interface, given both cosines
/// (cos_i, cos_t >= 0) and both indices.
inline float fresnel_dielectric(float cos_i, float cos_t, float eta_i, float eta_t) {
  const float r_par = (eta_t * cos_i - eta_i * cos_t) / (eta_t * cos_i + eta_i * cos_t);
  const float r_perp = (eta_i * cos_i - eta_t * cos_t) / (eta_i * cos_i + eta_t * cos_t);
  return std::clamp(0.5f * (r_par * r_par + r_perp * r_perp), 0.0f, 1.0f);
}

/// Fresnel reflectance from the incident cosine alone; 1 past the critical angle.
inline float fresnel_dielectric(float cos_i, float eta_i, float eta_t) {
  cos_i = std::clamp(cos_i, 0.0f, 1.0f);
  const float eta = eta_i / eta_t;
  const float k = 1.0f - eta * eta * (1.0f - cos_i * cos_i);
  if (k < 0.0f) return 1.0f;
  return fresnel_dielectric(cos_i, std::sqrt(k), eta_i, eta_t);
}

/// Schlick's approximation with a coloured F0 (conductors, mirrors).
inline Rgb fresnel_schlick(const Rgb& f0, float cos_i) {
  const float m = 1.0f - std::clamp(cos_i, 0.0f, 1.0f);
  const float m2 = m * m;
  return f0 + (Rgb(1.0f) - f0) * (m2 * m2 * m);
}

}  // namespace lancer
