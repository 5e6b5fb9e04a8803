// The GGX (Trowbridge-Reitz) microfacet model, isotropic, in a local frame with n = +z:
// distribution, height-correlated Smith masking, and visible-normal sampling (Heitz,
// "Sampling the GGX Distribution of Visible Normals", JCGT 7(4), 2018).
#pragma once

#include "lancer/bsdf/bsdf_sample.h"
#include "lancer/core/frame.h"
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

/// f cos of a GGX reflection lobe with Fresnel factor fresnel(wo.h): F D G2 / (4 cos_o).
template <typename Fresnel>
auto reflection_eval(const Vec3& wo, const Vec3& wi, float alpha, const Fresnel& fresnel) -> decltype(fresnel(1.0f)) {
  using T = decltype(fresnel(1.0f));
  if (wo.z <= 0.0f || wi.z <= 0.0f) return T(0.0f);
  const Vec3 h = glm::normalize(wo + wi);
  return fresnel(glm::dot(wo, h)) * (d(h, alpha) * g2(wo, wi, alpha) / (4.0f * wo.z));
}

/// A reflected direction from a visible normal: weight = F G2 / G1, pdf = reflection_pdf.
template <typename Fresnel>
BsdfSample sample_reflection(const Vec3& wo, float alpha, const Vec2& u, const Fresnel& fresnel) {
  BsdfSample s;
  if (wo.z <= 0.0f) return s;
  const Vec3 h = sample_visible_normal(wo, alpha, u);
  const float c = glm::dot(wo, h);
  s.wi = 2.0f * c * h - wo;
  if (s.wi.z <= 0.0f || c <= 0.0f) return BsdfSample{};
  s.pdf = visible_normal_pdf(wo, h, alpha) / (4.0f * c);
  if (!(s.pdf > 0.0f) || !std::isfinite(s.pdf)) return BsdfSample{};
  s.weight = Rgb(fresnel(c) * (g2(wo, s.wi, alpha) / g1(wo, alpha)));
  s.lobe = lobe::glossy | lobe::reflection;
  return s;
}

}  // namespace lancer::ggx
