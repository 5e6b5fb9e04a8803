// Smooth and rough dielectric interfaces. Rough transmission (Walter 2007, radiance form):
// f cos_i = T D G2 |wi.h| |wo.h| / (cos_o (wo.h + eta wi.h)^2), with h = +-normalize(wo + eta wi).
#include "lancer/bsdf/dielectric.h"

#include "lancer/bsdf/microfacet.h"
#include "lancer/bsdf/optics.h"

#include <cmath>

namespace lancer {
namespace {

/// Fresnel reflectance at a (micro) normal h with cos(wo, h) = c; 1 under total internal reflection.
float fresnel_at(float c, float eta) { return fresnel_dielectric(c, 1.0f, eta); }

/// The probability of choosing reflection at a microfacet whose Fresnel reflectance is f.
float reflect_probability(const DielectricBsdf& b, float f) {
  const float r = luminance(interface_reflection(b, f)), t = luminance(interface_transmission(b, f));
  return r + t > 0.0f ? r / (r + t) : 0.0f;
}

/// The half vector of a refraction wo -> wi (wi.z < 0), on wo's side; false when no microfacet
/// can refract wo into wi.
bool transmission_half_vector(const Vec3& wo, const Vec3& wi, float eta, Vec3& h) {
  h = wo + eta * wi;
  const float len2 = glm::dot(h, h);
  if (!(len2 > 0.0f)) return false;
  h /= std::sqrt(len2);
  if (h.z < 0.0f) h = -h;
  return glm::dot(wo, h) > 0.0f && glm::dot(wi, h) < 0.0f;
}

}  // namespace

Rgb eval(const DielectricBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask) {
  if (b.alpha <= 0.0f || !(mask & lobe::glossy) || wo.z <= 0.0f) return Rgb(0.0f);
  if (wi.z > 0.0f) {
    if (!(mask & lobe::reflection)) return Rgb(0.0f);
    return ggx::reflection_eval(wo, wi, b.alpha, [&](float c) { return interface_reflection(b, fresnel_at(c, b.eta)); });
  }
  if (!(mask & lobe::transmission) || wi.z == 0.0f) return Rgb(0.0f);
  Vec3 h;
  if (!transmission_half_vector(wo, wi, b.eta, h)) return Rgb(0.0f);
  const float oh = glm::dot(wo, h), ih = glm::dot(wi, h);
  const float denom = oh + b.eta * ih;
  const float f = fresnel_at(oh, b.eta);
  return interface_transmission(b, f) *
         (ggx::d(h, b.alpha) * ggx::g2(wo, wi, b.alpha) * std::abs(ih) * oh / (wo.z * denom * denom));
}

float pdf(const DielectricBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask) {
  if (b.alpha <= 0.0f || !(mask & lobe::glossy) || wo.z <= 0.0f) return 0.0f;
  const bool both = (mask & lobe::reflection) && (mask & lobe::transmission);
  if (wi.z > 0.0f) {
    if (!(mask & lobe::reflection)) return 0.0f;
    const Vec3 h = glm::normalize(wo + wi);
    const float oh = glm::dot(wo, h);
    if (oh <= 0.0f) return 0.0f;
    const float p = both ? reflect_probability(b, fresnel_at(oh, b.eta)) : 1.0f;
    return ggx::visible_normal_pdf(wo, h, b.alpha) / (4.0f * oh) * p;
  }
  if (!(mask & lobe::transmission) || wi.z == 0.0f) return 0.0f;
  Vec3 h;
  if (!transmission_half_vector(wo, wi, b.eta, h)) return 0.0f;
  const float oh = glm::dot(wo, h), ih = glm::dot(wi, h);
  const float denom = ih + oh / b.eta;
  const float p = both ? 1.0f - reflect_probability(b, fresnel_at(oh, b.eta)) : 1.0f;
  return ggx::visible_normal_pdf(wo, h, b.alpha) * std::abs(ih) / (denom * denom) * p;
}

BsdfSample sample(const DielectricBsdf& b, const Vec3& wo, float u1, const Vec2& u2, uint8_t mask) {
  BsdfSample s;
  if (b.alpha <= 0.0f || !(mask & lobe::glossy) || wo.z <= 0.0f) return s;
  const bool can_reflect = mask & lobe::reflection, can_transmit = mask & lobe::transmission;
  if (!can_reflect && !can_transmit) return s;
  const Vec3 h = ggx::sample_visible_normal(wo, b.alpha, u2);
  const float oh = glm::dot(wo, h);
  if (oh <= 0.0f) return s;
  Vec3 wt(0.0f);
  float cos_t = 0.0f;
  const bool refracts = refract(wo, h, 1.0f / b.eta, wt, cos_t);
  const float f = refracts ? fresnel_dielectric(oh, cos_t, 1.0f, b.eta) : 1.0f;
  const float p_reflect = can_reflect && can_transmit ? reflect_probability(b, f) : (can_reflect ? 1.0f : 0.0f);
  const float vndf = ggx::visible_normal_pdf(wo, h, b.alpha);
  if (u1 < p_reflect) {
    s.wi = 2.0f * oh * h - wo;
    if (s.wi.z <= 0.0f) return BsdfSample{};
    s.pdf = vndf / (4.0f * oh) * p_reflect;
    s.weight = interface_reflection(b, f) * (ggx::g2(wo, s.wi, b.alpha) / ggx::g1(wo, b.alpha) / p_reflect);
    s.lobe = lobe::glossy | lobe::reflection;
  } else {
    if (!refracts) return BsdfSample{};
    s.wi = glm::normalize(wt);
    if (s.wi.z >= 0.0f) return BsdfSample{};
    const float ih = glm::dot(s.wi, h), denom = ih + oh / b.eta;
    s.pdf = vndf * std::abs(ih) / (denom * denom) * (1.0f - p_reflect);
    s.weight = interface_transmission(b, f) *
               (ggx::g2(wo, s.wi, b.alpha) / ggx::g1(wo, b.alpha) / ((1.0f - p_reflect) * b.eta * b.eta));
    s.lobe = lobe::glossy | lobe::transmission;
  }
  if (!(s.pdf > 0.0f) || !std::isfinite(s.pdf)) return BsdfSample{};
  return s;
}

DeltaLobes delta_lobes(const DielectricBsdf& b, const Vec3& wo) {
  DeltaLobes d;
  if (b.alpha > 0.0f || wo.z <= 0.0f) return d;
  const Vec3 n(0.0f, 0.0f, 1.0f);
  Vec3 wt(0.0f);
  float cos_t = 0.0f;
  const bool refracts = refract(wo, n, 1.0f / b.eta, wt, cos_t);
  const float f = refracts ? fresnel_dielectric(wo.z, cos_t, 1.0f, b.eta) : 1.0f;
  d.add(Vec3(-wo.x, -wo.y, wo.z), interface_reflection(b, f), lobe::reflection);
  if (refracts) d.add(glm::normalize(wt), interface_transmission(b, f) / (b.eta * b.eta), lobe::transmission);
  return d;
}

}  // namespace lancer
