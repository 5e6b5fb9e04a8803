// Materials as plain data: what the integrator needs to shade a hit (no virtual dispatch).
#pragma once

#include "lancer/core/color.h"

#include <cstdint>
#include <string>

namespace lancer {

enum class MaterialKind : uint8_t {
  Diffuse,     // Lambert, optional normalised Blinn-Phong highlight for direct light
  Mirror,      // perfect specular reflection, Schlick Fresnel with F0 = reflectance
  Dielectric,  // smooth glass: exact Fresnel split into reflection and refraction
};

struct Material {
  std::string name;
  MaterialKind kind = MaterialKind::Diffuse;
  Rgb albedo{0.8f};          // diffuse reflectance (multiplied by the texture, if any)
  int32_t albedo_texture = -1;  // index into Scene::textures, -1 = none
  Rgb specular{0.0f};        // Blinn-Phong highlight colour (diffuse only)
  float exponent = 0.0f;     // Blinn-Phong exponent
  Rgb reflectance{1.0f};     // mirror F0
  float ior = 1.5f;          // dielectric index of refraction, relative to vacuum
  Rgb sigma_a{0.0f};         // absorption coefficient inside a dielectric, per scene unit
  Rgb ambient{0.0f};         // constant radiance added at every hit (classic ambient term)
  bool two_sided = true;     // false: the back side of the surface is black
};

}  // namespace lancer
