// The BSDF at a shading point: one of the material kinds, as plain data, with the contract every
// kind keeps (lobes, eval = f cos, pdf, sample, delta lobes), in the local shading frame.
#pragma once

#include "lancer/bsdf/conductor.h"
#include "lancer/bsdf/dielectric.h"
#include "lancer/bsdf/diffuse.h"
#include "lancer/bsdf/gltf_pbr.h"
#include "lancer/bsdf/thin_dielectric.h"

#include <variant>

namespace lancer {

using Bsdf = std::variant<DiffuseBsdf, ConductorBsdf, DielectricBsdf, ThinDielectricBsdf, GltfPbrBsdf>;

inline DeltaLobes delta_lobes(const DiffuseBsdf&, const Vec3&) { return {}; }

inline uint8_t lobes(const Bsdf& b) {
  return std::visit([](const auto& k) { return lobes(k); }, b);
}
inline Rgb eval(const Bsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask = lobe::all) {
  return std::visit([&](const auto& k) { return eval(k, wo, wi, mask); }, b);
}
inline float pdf(const Bsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask = lobe::all) {
  return std::visit([&](const auto& k) { return pdf(k, wo, wi, mask); }, b);
}
inline BsdfSample sample(const Bsdf& b, const Vec3& wo, float u1, const Vec2& u2, uint8_t mask = lobe::all) {
  return std::visit([&](const auto& k) { return sample(k, wo, u1, u2, mask); }, b);
}
inline DeltaLobes delta_lobes(const Bsdf& b, const Vec3& wo) {
  return std::visit([&](const auto& k) { return delta_lobes(k, wo); }, b);
}

}  // namespace lancer
