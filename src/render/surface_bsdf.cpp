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

/// The coat's normal in the BSDF's frame: exactly +z when it is the frame's own normal; the
/// frame's normal when the coat's would face away from wo.
Vec3 local_coat_normal(const ShadingPoint& sp) {
  if (sp.coat_ns == sp.frame.n || !(glm::dot(sp.coat_ns, sp.wo) > 1e-4f)) return Vec3(0.0f, 0.0f, 1.0f);
  return glm::normalize(sp.to_local(sp.coat_ns));
}

float clearcoat_weight(const Material& m, const ShadingPoint& sp, const std::vector<Texture>& textures) {
  return std::clamp(m.clearcoat * texel(textures, m.clearcoat_texture, sp.si.uv_of(m.clearcoat_uv)).r, 0.0f, 1.0f);
}

Bsdf pbr_bsdf(const Material& m, const ShadingPoint& sp, const std::vector<Texture>& textures, float eta) {
  const GltfPbrBsdf base = gltf_bsdf(m, sp, textures, eta);
  const float weight = m.clearcoat > 0.0f ? clearcoat_weight(m, sp, textures) : 0.0f;
  if (!(weight > 0.0f)) return base;
  ClearcoatBsdf b;
  b.base = base;
  b.weight = weight;
  const float r = m.clearcoat_roughness * texel(textures, m.clearcoat_roughness_texture, sp.si.uv_of(m.clearcoat_roughness_uv)).g;
  b.alpha = ggx_alpha(std::clamp(r, 0.0f, 1.0f));
  b.coat = Frame(local_coat_normal(sp));
  return b;
}

}  // namespace

float clearcoat_transmittance(const Material& m, const ShadingPoint& sp, const std::vector<Texture>& textures) {
  if (m.kind != MaterialKind::Pbr || !(m.clearcoat > 0.0f)) return 1.0f;
  ClearcoatBsdf b;
  b.weight = clearcoat_weight(m, sp, textures);
  b.coat = Frame(local_coat_normal(sp));
  return 1.0f - clearcoat_reflectance(b, sp.to_local(sp.wo));
}

Bsdf make_bsdf(const Material& m, const ShadingPoint& sp, const std::vector<Texture>& textures, float eta) {
  switch (m.kind) {
    case MaterialKind::Diffuse: {
      DiffuseBsdf b;
      b.albedo = m.albedo * Rgb(sp.si.color) * Rgb(texel(textures, m.albedo_texture, sp.si.uv_of(m.albedo_uv)));
      b.highlight = m.highlight;
      b.exponent = m.highlight_exponent;
      return b;
    }
    case MaterialKind::Mirror: return ConductorBsdf{m.reflectance, ggx_alpha(m.roughness)};
    case MaterialKind::Dielectric: {
      DielectricBsdf b;
      b.eta = eta;
      b.alpha = ggx_alpha(m.roughness);
      return b;
    }
    case MaterialKind::Pbr: return pbr_bsdf(m, sp, textures, eta);
  }
  return DiffuseBsdf{};
}

}  // namespace lancer
