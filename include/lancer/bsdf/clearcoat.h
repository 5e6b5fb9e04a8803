// KHR_materials_clearcoat: a glTF metallic-roughness base under a clear coat, layered as the
// extension's fresnel_coat says: f = base (1 - c Fc) + c Fc D G2 / (4 |nc.v| |nc.l|), with
// Fc = Schlick(F0 = 0.04 (IOR 1.5), |nc.v|), GGX D and height-correlated Smith G2 about the
// coat's own normal nc. A smooth coat is a delta reflection about nc, traced like the others.
#pragma once

#include "lancer/bsdf/gltf_pbr.h"
#include "lancer/core/frame.h"

namespace lancer {

struct ClearcoatBsdf {
  GltfPbrBsdf base;
  float weight = 0.0f;      // clearcoatFactor x clearcoatTexture R, in [0, 1]
  float alpha = 0.0f;       // the coat's GGX alpha (roughness squared); 0 = smooth: a delta reflection
  Frame coat;               // the coat's normal (coat.n) in the base's local frame, unit, with coat.n . wo > 0 wanted
};

/// F0 of the coat: ((1.5 - 1) / (1.5 + 1))^2.
constexpr float clearcoat_f0 = 0.04f;

/// c Fc at wo: the share of light the coat reflects, which the base below loses (also its emission).
float clearcoat_reflectance(const ClearcoatBsdf& b, const Vec3& wo);

uint8_t lobes(const ClearcoatBsdf& b);
Rgb eval(const ClearcoatBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask = lobe::all);
float pdf(const ClearcoatBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask = lobe::all);
/// With both the coat and a base lobe in mask, u1 chooses between them (then the base reuses it).
BsdfSample sample(const ClearcoatBsdf& b, const Vec3& wo, float u1, const Vec2& u2, uint8_t mask = lobe::all);
/// The base's delta lobes times 1 - c Fc, and the smooth coat's mirror reflection about nc (c Fc),
/// merged with the base's reflection when both normals agree.
DeltaLobes delta_lobes(const ClearcoatBsdf& b, const Vec3& wo);

}  // namespace lancer
