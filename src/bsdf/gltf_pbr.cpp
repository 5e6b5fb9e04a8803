// glTF metallic-roughness: diffuse = (1 - metallic)(1 - specular max(F)) (1 - transmission)
// base / pi, specular = F_mix D G2 / (4 cos_o cos_i) (spec Appendix B, fresnel_mix and
// conductor_fresnel with Schlick); transmission through the attached interface.
#include "lancer/bsdf/gltf_pbr.h"

#include "lancer/bsdf/microfacet.h"
#include "lancer/bsdf/optics.h"

#include <algorithm>

namespace lancer {
namespace {

Rgb schlick_dielectric(const GltfPbrBsdf& b, float c) { return fresnel_schlick(b.dielectric_f0, c); }

Rgb diffuse_eval(const GltfPbrBsdf& b, const Vec3& wo, const Vec3& wi) {
  if (wo.z <= 0.0f || wi.z <= 0.0f) return Rgb(0.0f);
  const Vec3 h = glm::normalize(wo + wi);
  const float f = max_component(schlick_dielectric(b, std::max(0.0f, glm::dot(wo, h))));
  return (1.0f - b.metallic) * (1.0f - b.specular * f) * (1.0f - b.transmission) * b.base_color * (inv_pi * wi.z);
}

bool has_diffuse(const GltfPbrBsdf& b) { return b.metallic < 1.0f && b.transmission < 1.0f && max_component(b.base_color) > 0.0f; }

/// How often sample() picks the glossy lobe when it may pick either: its share of the albedo at wo.
float glossy_probability(const GltfPbrBsdf& b, const Vec3& wo) {
  const float d = has_diffuse(b) ? luminance(b.base_color) * (1.0f - b.metallic) * (1.0f - b.transmission) : 0.0f;
  const float g = luminance(gltf_specular_fresnel(b, wo.z)) + (b.interface != GltfPbrBsdf::Interface::None ? b.transmission : 0.0f);
  return d + g > 0.0f ? std::clamp(g / (d + g), 0.05f, 0.95f) : 0.5f;
}

Rgb glossy_eval(const GltfPbrBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask) {
  switch (b.interface) {
    case GltfPbrBsdf::Interface::Volume: return eval(b.volume, wo, wi, mask);
    case GltfPbrBsdf::Interface::Thin: return eval(b.thin, wo, wi, mask);
    default:
      if (b.alpha <= 0.0f || !(mask & lobe::reflection)) return Rgb(0.0f);
      return ggx::reflection_eval(wo, wi, b.alpha, [&](float c) { return gltf_specular_fresnel(b, c); });
  }
}

float glossy_pdf(const GltfPbrBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask) {
  switch (b.interface) {
    case GltfPbrBsdf::Interface::Volume: return pdf(b.volume, wo, wi, mask);
    case GltfPbrBsdf::Interface::Thin: return pdf(b.thin, wo, wi, mask);
    default: return b.alpha > 0.0f && (mask & lobe::reflection) ? ggx::reflection_pdf(wo, wi, b.alpha) : 0.0f;
  }
}

}  // namespace

Rgb gltf_specular_fresnel(const GltfPbrBsdf& b, float c) {
  return (1.0f - b.metallic) * b.specular * schlick_dielectric(b, c) + b.metallic * fresnel_schlick(b.base_color, c);
}

uint8_t lobes(const GltfPbrBsdf& b) {
  uint8_t l = has_diffuse(b) ? uint8_t(lobe::diffuse | lobe::reflection) : uint8_t(0);
  switch (b.interface) {
    case GltfPbrBsdf::Interface::Volume: return l | lobes(b.volume);
    case GltfPbrBsdf::Interface::Thin: return l | lobes(b.thin);
    default: return l | lobe::reflection | (b.alpha > 0.0f ? lobe::glossy : lobe::delta);
  }
}

Rgb eval(const GltfPbrBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask) {
  Rgb f(0.0f);
  if ((mask & lobe::diffuse) && (mask & lobe::reflection)) f += diffuse_eval(b, wo, wi);
  if (mask & lobe::glossy) f += glossy_eval(b, wo, wi, mask);
  return f;
}

float pdf(const GltfPbrBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask) {
  const bool diffuse = (mask & lobe::diffuse) && (mask & lobe::reflection) && has_diffuse(b);
  const bool glossy = (mask & lobe::glossy) && (lobes(b) & lobe::glossy);
  const float pd = diffuse ? cosine_hemisphere_pdf(wi.z) : 0.0f;
  const float pg = glossy ? glossy_pdf(b, wo, wi, mask) : 0.0f;
  if (diffuse && glossy) {
    const float p = glossy_probability(b, wo);
    return p * pg + (1.0f - p) * pd;
  }
  return pd + pg;
}

BsdfSample sample(const GltfPbrBsdf& b, const Vec3& wo, float u1, const Vec2& u2, uint8_t mask) {
  if (wo.z <= 0.0f) return BsdfSample{};
  const bool diffuse = (mask & lobe::diffuse) && (mask & lobe::reflection) && has_diffuse(b);
  const bool glossy = (mask & lobe::glossy) && (lobes(b) & lobe::glossy);
  if (!diffuse && !glossy) return BsdfSample{};
  bool pick_glossy = glossy;
  if (diffuse && glossy) {
    const float p = glossy_probability(b, wo);
    pick_glossy = u1 < p;
    u1 = pick_glossy ? u1 / p : (u1 - p) / (1.0f - p);  // reuse u1 for the lobe's own choice
  }
  BsdfSample s;
  if (pick_glossy) {
    const uint8_t glossy_mask = mask & uint8_t(~lobe::diffuse);
    switch (b.interface) {
      case GltfPbrBsdf::Interface::Volume: s = sample(b.volume, wo, u1, u2, glossy_mask); break;
      case GltfPbrBsdf::Interface::Thin: s = sample(b.thin, wo, u1, u2, glossy_mask); break;
      default: s = ggx::sample_reflection(wo, b.alpha, u2, [&](float c) { return gltf_specular_fresnel(b, c); });
    }
  } else {
    s.wi = cosine_hemisphere(u2);
    s.lobe = lobe::diffuse | lobe::reflection;
    s.pdf = cosine_hemisphere_pdf(s.wi.z);
  }
  if (!s) return BsdfSample{};
  if (diffuse && glossy) {
    // the mixture's density and the whole f cos over it
    s.pdf = pdf(b, wo, s.wi, mask);
    if (!(s.pdf > 0.0f)) return BsdfSample{};
    s.weight = eval(b, wo, s.wi, mask) / s.pdf;
  } else if (!pick_glossy) {
    s.weight = diffuse_eval(b, wo, s.wi) / s.pdf;
  }
  return s;
}

DeltaLobes delta_lobes(const GltfPbrBsdf& b, const Vec3& wo) {
  switch (b.interface) {
    case GltfPbrBsdf::Interface::Volume: return delta_lobes(b.volume, wo);
    case GltfPbrBsdf::Interface::Thin: return delta_lobes(b.thin, wo);
    default: {
      DeltaLobes d;
      if (b.alpha <= 0.0f && wo.z > 0.0f) d.add(Vec3(-wo.x, -wo.y, wo.z), gltf_specular_fresnel(b, wo.z), lobe::reflection);
      return d;
    }
  }
}

}  // namespace lancer
