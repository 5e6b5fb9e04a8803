// The GGX (Trowbridge-Reitz) microfacet model, isotropic, in a local frame with n = +z:
// distribution, height-correlated Smith masking, and visible-normal sampling (Heitz,
// "Sampling the GGX Distribution of Visible Normals", JCGT 7(4), 2018).
#pragma once

#include "lancer/core/math.h"

namespace lancer::ggx {

/// D(h): the normal distribution (h unit, local frame).
float d(const Vec3& h, float alpha);
/// Smith's Lambda for direction w.
float lambda(const Vec3& w, float alpha);
/// Masking of one direction, 1 / (1 + Lambda).
inline float g1(const Vec3& w, float alpha) { return 1.0f / (1.0f + lambda(w, alpha)); }
/// Height-correlated masking-shadowing, 1 / (1 + Lambda(wo) + Lambda(wi)).
inline float g2(const Vec3& wo, const Vec3& wi, float alpha) { return 1.0f / (1.0f + lambda(wo, alpha) + lambda(wi, alpha)); }

/// A visible normal for wo (wo.z > 0) from u in [0,1)^2.
Vec3 sample_visible_normal(const Vec3& wo, float alpha, const Vec2& u);
/// Density of sample_visible_normal: G1(wo) max(0, wo.h) D(h) / wo.z.
float visible_normal_pdf(const Vec3& wo, const Vec3& h, float alpha);

/// Reflection: the pdf (solid angle) of wi = reflect(wo, h) with h from sample_visible_normal.
float reflection_pdf(const Vec3& wo, const Vec3& wi, float alpha);

/// A local frame around unit n.
struct Frame {
  Vec3 t, b, n;
  explicit Frame(const Vec3& normal) : n(normal) { orthonormal_basis(n, t, b); }
  Vec3 to_local(const Vec3& v) const { return Vec3(glm::dot(v, t), glm::dot(v, b), glm::dot(v, n)); }
  Vec3 to_world(const Vec3& v) const { return v.x * t + v.y * b + v.z * n; }
};

}  // namespace lancer::ggx
