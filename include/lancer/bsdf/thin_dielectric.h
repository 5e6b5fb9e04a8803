// A thin dielectric wall (glTF transmission without a volume): it reflects like one interface
// seen from outside (exact Fresnel with the wall's index) and lets the rest through unbent,
// tinted; rough walls reflect through a GGX lobe, their transmission stays straight.
#pragma once

#include "lancer/bsdf/bsdf_sample.h"

namespace lancer {

struct ThinDielectricBsdf {
  float eta = 1.5f;            // the wall's index of refraction, relative to the media around it
  float alpha = 0.0f;          // GGX alpha of the reflection; 0 = smooth
  float fresnel_scale = 1.0f;  // as DielectricBsdf
  Rgb extra_reflection{0.0f};
  Rgb tint{1.0f};
};

inline uint8_t lobes(const ThinDielectricBsdf& b) {
  return lobe::reflection | lobe::transmission | lobe::delta | (b.alpha > 0.0f ? lobe::glossy : 0);
}
Rgb eval(const ThinDielectricBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask = lobe::all);
float pdf(const ThinDielectricBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask = lobe::all);
BsdfSample sample(const ThinDielectricBsdf& b, const Vec3& wo, float u1, const Vec2& u2, uint8_t mask = lobe::all);
/// Smooth: reflection and straight transmission; rough: the straight transmission only, weighted
/// by the Fresnel reflectance at the macro normal.
DeltaLobes delta_lobes(const ThinDielectricBsdf& b, const Vec3& wo);

}  // namespace lancer
