// Materials as plain data: what the integrator needs to shade a hit (no virtual dispatch).
#pragma once

#include "lancer/core/color.h"

#include <cstdint>
#include <string>

namespace lancer {

enum class MaterialKind : uint8_t {
  Diffuse,     // Lambert, optional normalised Blinn-Phong highlight for direct light
  Mirror,      // conductor: Schlick Fresnel with F0 = reflectance; perfect mirror or GGX when rough
  Dielectric,  // glass: exact Fresnel split into reflection and refraction; GGX (Walter 2007) when rough
  Pbr,         // glTF metallic-roughness (+ specular, transmission, volume, emission)
};

enum class AlphaMode : uint8_t { Opaque, Mask, Blend };

/// Where a texture slot reads its uv: one of the mesh's two uv sets (0 = TriangleMesh::uvs,
/// 1 = uvs1), then an affine map (glTF KHR_texture_transform): uv' = (row_u . (u, v, 1), row_v . (u, v, 1)).
struct UvMapping {
  uint8_t set = 0;
  Vec3 row_u{1.0f, 0.0f, 0.0f};
  Vec3 row_v{0.0f, 1.0f, 0.0f};

  Vec2 apply(const Vec2& uv) const {
    return Vec2(row_u.x * uv.x + row_u.y * uv.y + row_u.z, row_v.x * uv.x + row_v.y * uv.y + row_v.z);
  }
  bool is_identity() const { return row_u == Vec3(1.0f, 0.0f, 0.0f) && row_v == Vec3(0.0f, 1.0f, 0.0f); }
};

/// What a ray sees on the back of a surface (by winding) of an opaque material.
enum class BackFace : uint8_t {
  Shade,  // shaded like the front (two-sided)
  Black,  // nothing: the back reflects no light
  Cull,   // invisible: camera and specular rays pass through (glTF doubleSided = false)
};

struct Material {
  std::string name;
  MaterialKind kind = MaterialKind::Diffuse;
  // diffuse albedo; Pbr base colour (texture alpha x `alpha` = coverage)
  Rgb albedo{0.8f};
  int32_t albedo_texture = -1;  // index into Scene::textures, -1 = none
  UvMapping albedo_uv;          // each texture slot's uv set and transform (albedo_uv also for coverage)
  // diffuse highlight
  Rgb specular{0.0f};
  float exponent = 0.0f;
  // mirror
  Rgb reflectance{1.0f};
  // dielectric, Pbr transmission
  float ior = 1.5f;          // relative to vacuum
  Rgb sigma_a{0.0f};         // absorption coefficient inside, per scene unit
  int priority = 0;          // nested media: where volumes overlap, the higher priority one is inside
  // Pbr
  float metallic = 1.0f;
  float roughness = 0.0f;                 // mirror, dielectric, Pbr: perceptual; GGX alpha = roughness^2
  int32_t metallic_roughness_texture = -1;  // B = metallic, G = roughness
  UvMapping metallic_roughness_uv;
  float specular_factor = 1.0f;           // KHR_materials_specular
  Rgb specular_color{1.0f};
  float transmission = 0.0f;              // KHR_materials_transmission
  int32_t transmission_texture = -1;      // R x transmission (linear)
  UvMapping transmission_uv;
  bool thin_walled = true;                // no KHR_materials_volume: no bending, no absorption
  int32_t normal_texture = -1;            // the mesh's tangents follow normal_uv's set and transform
  UvMapping normal_uv;
  float normal_scale = 1.0f;
  AlphaMode alpha_mode = AlphaMode::Opaque;
  float alpha = 1.0f;
  float alpha_cutoff = 0.5f;
  // all kinds
  Rgb emission{0.0f};        // emitted radiance (front side, or both when not culled/black)
  int32_t emission_texture = -1;
  UvMapping emission_uv;
  Rgb ambient{0.0f};         // constant radiance added at every hit (classic ambient term)
  BackFace back_face = BackFace::Shade;

  bool emits() const { return emission.r > 0.0f || emission.g > 0.0f || emission.b > 0.0f; }
};

}  // namespace lancer
