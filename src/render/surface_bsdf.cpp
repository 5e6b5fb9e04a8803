// Materials to BSDFs at a point: textures resolved, glTF's metallic-roughness factors combined.
#include "lancer/render/surface_bsdf.h"

#include "lancer/bsdf/optics.h"

#include <algorithm>

namespace lancer {
namespace {

Vec4 texel(const std::vector<Texture>& textures, int32_t index, const Vec2& uv) {
  return index >= 0 ? eval_texture(textures[size_t(index)], uv) : Vec4(1.0f);
}

GltfPbrBsdf gltf_bsdf(const Material& m, const ShadingPoint& sp, const std::vector<Texture>& textures, float eta) {
  GltfPbrBsdf b;
  const SurfaceInteraction& si = sp.si;
  // each texture at its slot's uv (set and KHR_texture_transform); COLOR_0 into the base colour
  b.base_color = m.albedo * Rgb(si.color) * Rgb(texel(textures, m.albedo_texture, si.uv_of(m.albedo_uv)));
  const Vec4 mr = texel(textures, m.metallic_roughness_texture, si.uv_of(m.metallic_roughness_uv));
  b.metallic = std::clamp(m.metallic * mr.b, 0.0f, 1.0f);
  b.alpha = ggx_alpha(std::clamp(m.roughness * mr.g, 0.0f, 1.0f));
  const float r = (m.ior - 1.0f) / (m.ior + 1.0f);
  b.dielectric_f0 = glm::min(Rgb(r * r) * m.specular_color, Rgb(1.0f));
  b.specular = m.specular_factor;
  b.transmission = std::clamp(m.transmission * texel(textures, m.transmission_texture, si.uv_of(m.transmission_uv)).r, 0.0f, 1.0f);
  if (b.transmission > 0.0f) {
    // the transmitted share is a dielectric interface: exact Fresnel for its reflection, the
    // metal part added at the macro normal
    const float scale = (1.0f - b.metallic) * b.specular;
    const Rgb metal = b.metallic * fresnel_schlick(b.base_color, std::abs(glm::dot(sp.ns, sp.wo)));
    const Rgb tint = (1.0f - b.metallic) * b.transmission * b.base_color;
    if (m.thin_walled) {
      b.interface = GltfPbrBsdf::Interface::Thin;
      b.thin = {m.ior, b.alpha, scale, metal, tint};
    } else {
      b.interface = GltfPbrBsdf::Interface::Volume;
      b.volume = {eta, b.alpha, scale, metal, tint};
    }
  }
  return b;
}

}  // namespace

Bsdf make_bsdf(const Material& m, const ShadingPoint& sp, const std::vector<Texture>& textures, float eta) {
  switch (m.kind) {
    case MaterialKind::Diffuse: {
      DiffuseBsdf b;
      b.albedo = m.albedo * Rgb(sp.si.color) * Rgb(texel(textures, m.albedo_texture, sp.si.uv_of(m.albedo_uv)));
      b.highlight = m.specular;
      b.exponent = m.exponent;
      return b;
    }
    case MaterialKind::Mirror: return ConductorBsdf{m.reflectance, ggx_alpha(m.roughness)};
    case MaterialKind::Dielectric: {
      DielectricBsdf b;
      b.eta = eta;
      b.alpha = ggx_alpha(m.roughness);
      return b;
    }
    case MaterialKind::Pbr: return gltf_bsdf(m, sp, textures, eta);
  }
  return DiffuseBsdf{};
}

}  // namespace lancer
