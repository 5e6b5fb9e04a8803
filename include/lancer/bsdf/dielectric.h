// An interface between two dielectric media: exact Fresnel, Snell refraction and total internal
// reflection; smooth (two delta lobes, traced by splitting) or rough (GGX, Walter et al. 2007,
// with visible-normal sampling). Transmitted radiance is scaled by 1 / eta^2 (radiance transport).
#pragma once

#include "lancer/bsdf/bsdf_sample.h"

namespace lancer {

struct DielectricBsdf {
  float eta = 1.5f;            // eta_t / eta_i: the index beyond the surface over the index on wo's side
  float alpha = 0.0f;          // GGX alpha; 0 = smooth
  float fresnel_scale = 1.0f;  // scales the Fresnel reflectance F (glTF: (1 - metallic) specular)
  Rgb extra_reflection{0.0f};  // reflection added to fresnel_scale F (glTF: the metal part)
  Rgb tint{1.0f};              // scales the transmitted part 1 - fresnel_scale F (glTF: (1 - metallic) transmission base)
};

/// Reflected and transmitted weights for a Fresnel reflectance f (before the 1 / eta^2 factor).
inline Rgb interface_reflection(const DielectricBsdf& b, float f) { return b.fresnel_scale * f + b.extra_reflection; }
inline Rgb interface_transmission(const DielectricBsdf& b, float f) { return (1.0f - b.fresnel_scale * f) * b.tint; }

inline uint8_t lobes(const DielectricBsdf& b) {
  return lobe::reflection | lobe::transmission | (b.alpha > 0.0f ? lobe::glossy : lobe::delta);
}
Rgb eval(const DielectricBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask = lobe::all);
float pdf(const DielectricBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask = lobe::all);
/// u1 chooses reflection or transmission (in proportion to their weights at the sampled microfacet).
BsdfSample sample(const DielectricBsdf& b, const Vec3& wo, float u1, const Vec2& u2, uint8_t mask = lobe::all);
DeltaLobes delta_lobes(const DielectricBsdf& b, const Vec3& wo);

}  // namespace lancer
