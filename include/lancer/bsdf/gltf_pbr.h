// The glTF 2.0 metallic-roughness BSDF (spec Appendix B): a Lambert base under a GGX specular
// layer mixed by metallic (Schlick Fresnel, KHR_materials_specular), and, with
// KHR_materials_transmission, a dielectric interface (a volume or a thin wall) in place of the
// specular layer for the transmitted share.
#pragma once

#include "lancer/bsdf/dielectric.h"
#include "lancer/bsdf/thin_dielectric.h"

namespace lancer {

struct GltfPbrBsdf {
  Rgb base_color{1.0f};
  float metallic = 0.0f;
  float alpha = 0.0f;           // GGX alpha (roughness squared); 0 = smooth: a delta reflection
  Rgb dielectric_f0{0.04f};     // ((ior - 1) / (ior + 1))^2 x specular colour
  float specular = 1.0f;        // KHR_materials_specular factor
  float transmission = 0.0f;    // KHR_materials_transmission factor
  enum class Interface : uint8_t { None, Volume, Thin } interface = Interface::None;
  DielectricBsdf volume;        // Interface::Volume: the refracting interface
  ThinDielectricBsdf thin;      // Interface::Thin
};

/// Fresnel factor of the specular layer at cos(wo, h): dielectric and metal mixed.
Rgb gltf_specular_fresnel(const GltfPbrBsdf& b, float cos_theta);

uint8_t lobes(const GltfPbrBsdf& b);
Rgb eval(const GltfPbrBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask = lobe::all);
float pdf(const GltfPbrBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask = lobe::all);
/// With both the diffuse and the glossy lobes in mask, u1 chooses between them.
BsdfSample sample(const GltfPbrBsdf& b, const Vec3& wo, float u1, const Vec2& u2, uint8_t mask = lobe::all);
DeltaLobes delta_lobes(const GltfPbrBsdf& b, const Vec3& wo);

}  // namespace lancer
