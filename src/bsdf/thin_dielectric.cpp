// Thin dielectric walls.
#include "lancer/bsdf/thin_dielectric.h"

#include "lancer/bsdf/microfacet.h"
#include "lancer/bsdf/optics.h"

namespace lancer {
namespace {

Rgb reflection(const ThinDielectricBsdf& b, float c) { return b.fresnel_scale * fresnel_dielectric(c, 1.0f, b.eta) + b.extra_reflection; }
Rgb transmission(const ThinDielectricBsdf& b, float c) { return (1.0f - b.fresnel_scale * fresnel_dielectric(c, 1.0f, b.eta)) * b.tint; }

}  // namespace

Rgb eval(const ThinDielectricBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask) {
  if (b.alpha <= 0.0f || !(mask & lobe::glossy) || !(mask & lobe::reflection)) return Rgb(0.0f);
  return ggx::reflection_eval(wo, wi, b.alpha, [&](float c) { return reflection(b, c); });
}

float pdf(const ThinDielectricBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask) {
  if (b.alpha <= 0.0f || !(mask & lobe::glossy) || !(mask & lobe::reflection)) return 0.0f;
  return ggx::reflection_pdf(wo, wi, b.alpha);
}

BsdfSample sample(const ThinDielectricBsdf& b, const Vec3& wo, float, const Vec2& u2, uint8_t mask) {
  if (b.alpha <= 0.0f || !(mask & lobe::glossy) || !(mask & lobe::reflection)) return BsdfSample{};
  return ggx::sample_reflection(wo, b.alpha, u2, [&](float c) { return reflection(b, c); });
}

DeltaLobes delta_lobes(const ThinDielectricBsdf& b, const Vec3& wo) {
  DeltaLobes d;
  if (wo.z <= 0.0f) return d;
  if (b.alpha <= 0.0f) d.add(Vec3(-wo.x, -wo.y, wo.z), reflection(b, wo.z), lobe::reflection);
  d.add(-wo, transmission(b, wo.z), lobe::transmission);
  return d;
}

}  // namespace lancer
