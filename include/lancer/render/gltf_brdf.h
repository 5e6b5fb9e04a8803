// The glTF 2.0 reference BRDF (spec Appendix B): Lambert diffuse + GGX specular with Schlick
// Fresnel, mixed by metallic, with KHR_materials_specular and _transmission weights.
#pragma once

#include "lancer/core/color.h"
#include "lancer/core/math.h"
#include "lancer/scene/interaction.h"
#include "lancer/scene/material.h"
#include "lancer/scene/texture.h"

#include <vector>

namespace lancer {

/// A Pbr material evaluated at one point (factors x textures x vertex colour).
struct PbrPoint {
  Rgb base_color{1.0f};
  float metallic = 0.0f;
  float roughness = 1.0f;
  float alpha = 1.0f;  // GGX alpha = roughness^2
  Rgb dielectric_f0{0.04f};
  float specular = 1.0f;
  float transmission = 0.0f;
};

/// Below this roughness a surface is a delta (mirror/glass) lobe, traced with specular rays.
constexpr float smooth_roughness = 0.01f;

/// Each texture is read at its slot's uv (set and transform); the base colour is multiplied by the vertex colour.
PbrPoint resolve_pbr(const Material& m, const std::vector<Texture>& textures, const SurfaceInteraction& si);

/// f(wo, wi) cos(theta_i) split into the diffuse layer and the GGX specular lobe (zero for
/// smooth surfaces, whose lobe is a delta traced by specular rays); n on the side of wo.
struct BrdfParts {
  Rgb diffuse{0.0f};
  Rgb specular{0.0f};
};
BrdfParts gltf_brdf_parts(const PbrPoint& p, const Vec3& n, const Vec3& wo, const Vec3& wi);

/// The whole f(wo, wi) cos(theta_i).
inline Rgb gltf_brdf_cos(const PbrPoint& p, const Vec3& n, const Vec3& wo, const Vec3& wi) {
  const BrdfParts b = gltf_brdf_parts(p, n, wo, wi);
  return b.diffuse + b.specular;
}

/// The Fresnel factor of the specular lobe at cos(wo, h): dielectric layer and metal mixed.
Rgb gltf_specular_fresnel(const PbrPoint& p, float cos_theta);

/// Schlick Fresnel of the dielectric layer, KHR_materials_specular form: f0 + (1 - f0)(1 - c)^5.
Rgb dielectric_fresnel(const PbrPoint& p, float cos_theta);

/// GGX normal distribution D(h) for unit n.h.
float ggx_d(float n_dot_h, float alpha);
/// Height-correlated Smith visibility V = G / (4 |n.l| |n.v|).
float smith_v(float n_dot_l, float n_dot_v, float alpha);

}  // namespace lancer
