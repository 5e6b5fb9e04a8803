// Mirror and GGX conductor: f cos = F(wo.h) D G2 / (4 cos_o); sampled weight F G2 / G1.
#include "lancer/bsdf/conductor.h"

#include "lancer/bsdf/microfacet.h"
#include "lancer/bsdf/optics.h"

namespace lancer {

Rgb eval(const ConductorBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask) {
  if (b.alpha <= 0.0f || !(mask & lobe::glossy)) return Rgb(0.0f);
  return ggx::reflection_eval(wo, wi, b.alpha, [&](float c) { return fresnel_schlick(b.f0, c); });
}

float pdf(const ConductorBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask) {
  if (b.alpha <= 0.0f || !(mask & lobe::glossy)) return 0.0f;
  return ggx::reflection_pdf(wo, wi, b.alpha);
}

BsdfSample sample(const ConductorBsdf& b, const Vec3& wo, float, const Vec2& u2, uint8_t mask) {
  if (b.alpha <= 0.0f || !(mask & lobe::glossy)) return BsdfSample{};
  return ggx::sample_reflection(wo, b.alpha, u2, [&](float c) { return fresnel_schlick(b.f0, c); });
}

DeltaLobes delta_lobes(const ConductorBsdf& b, const Vec3& wo) {
  DeltaLobes d;
  if (b.alpha <= 0.0f && wo.z > 0.0f) d.add(Vec3(-wo.x, -wo.y, wo.z), fresnel_schlick(b.f0, wo.z), lobe::reflection);
  return d;
}

}  // namespace lancer
