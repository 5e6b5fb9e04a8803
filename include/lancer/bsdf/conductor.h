// A conductor with Schlick's Fresnel (F0 = reflectance): a perfect mirror, or GGX microfacets
// (visible-normal sampling) when rough.
#pragma once

#include "lancer/bsdf/bsdf_sample.h"

namespace lancer {

struct ConductorBsdf {
  Rgb f0{1.0f};
  float alpha = 0.0f;  // GGX alpha (perceptual roughness squared); 0 = perfect mirror
};

inline uint8_t lobes(const ConductorBsdf& b) { return lobe::reflection | (b.alpha > 0.0f ? lobe::glossy : lobe::delta); }
Rgb eval(const ConductorBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask = lobe::all);
float pdf(const ConductorBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask = lobe::all);
BsdfSample sample(const ConductorBsdf& b, const Vec3& wo, float u1, const Vec2& u2, uint8_t mask = lobe::all);
DeltaLobes delta_lobes(const ConductorBsdf& b, const Vec3& wo);

}  // namespace lancer
