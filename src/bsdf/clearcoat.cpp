// The clear coat over a glTF base: KHR_materials_clearcoat's fresnel_coat with the coat's GGX
// lobe about its own normal (no Fresnel inside the lobe: Fc weights the whole layer, at nc.v).
#include "lancer/bsdf/clearcoat.h"

#include "lancer/bsdf/microfacet.h"
#include "lancer/bsdf/optics.h"

#include <algorithm>
#include <cmath>

namespace lancer {
namespace {

float one(float) { return 1.0f; }

bool coat_glossy(const ClearcoatBsdf& b, uint8_t mask) {
  return b.weight > 0.0f && b.alpha > 0.0f && (mask & lobe::glossy) && (mask & lobe::reflection);
}

/// Whether sample(base, mask) can return a direction (gltf_pbr's own conditions).
bool base_sampled(const GltfPbrBsdf& g, uint8_t mask) {
  const uint8_t l = lobes(g);
  return ((mask & lobe::glossy) && (l & lobe::glossy)) || ((mask & lobe::diffuse) && (mask & lobe::reflection) && (l & lobe::diffuse));
}

/// f cos of the coat's lobe alone, without c Fc: D G2 / (4 nc.v), cosines about nc.
float coat_lobe(const ClearcoatBsdf& b, const Vec3& wo, const Vec3& wi) {
  return ggx::reflection_eval(b.coat.to_local(wo), b.coat.to_local(wi), b.alpha, one);
}

float coat_pdf(const ClearcoatBsdf& b, const Vec3& wo, const Vec3& wi) {
  return ggx::reflection_pdf(b.coat.to_local(wo), b.coat.to_local(wi), b.alpha);
}

/// How often sample() picks the coat when it may pick either: its share of the albedo at wo.
float coat_probability(const ClearcoatBsdf& b, const Vec3& wo, uint8_t mask) {
  const GltfPbrBsdf& g = b.base;
  const float cf = clearcoat_reflectance(b, wo);
  float base = luminance(gltf_specular_fresnel(g, wo.z));
  if (g.interface != GltfPbrBsdf::Interface::None) base += g.transmission;
  if (mask & lobe::diffuse) base += luminance(g.base_color) * (1.0f - g.metallic) * (1.0f - g.transmission);
  base *= 1.0f - cf;
  return cf + base > 0.0f ? std::clamp(cf / (cf + base), 0.05f, 0.95f) : 0.5f;
}

}  // namespace

float clearcoat_reflectance(const ClearcoatBsdf& b, const Vec3& wo) {
  return b.weight * fresnel_schlick(Rgb(clearcoat_f0), std::abs(glm::dot(wo, b.coat.n))).g;
}

uint8_t lobes(const ClearcoatBsdf& b) {
  const uint8_t l = lobes(b.base);
  if (!(b.weight > 0.0f)) return l;
  return l | lobe::reflection | (b.alpha > 0.0f ? lobe::glossy : lobe::delta);
}

Rgb eval(const ClearcoatBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask) {
  Rgb f = (1.0f - clearcoat_reflectance(b, wo)) * eval(b.base, wo, wi, mask);
  if (coat_glossy(b, mask)) f += Rgb(clearcoat_reflectance(b, wo) * coat_lobe(b, wo, wi));
  return f;
}

float pdf(const ClearcoatBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask) {
  const bool coat = coat_glossy(b, mask), base = base_sampled(b.base, mask);
  if (coat && base) {
    const float p = coat_probability(b, wo, mask);
    return p * coat_pdf(b, wo, wi) + (1.0f - p) * pdf(b.base, wo, wi, mask);
  }
  if (coat) return coat_pdf(b, wo, wi);
  return pdf(b.base, wo, wi, mask);
}

BsdfSample sample(const ClearcoatBsdf& b, const Vec3& wo, float u1, const Vec2& u2, uint8_t mask) {
  const bool coat = coat_glossy(b, mask), base = base_sampled(b.base, mask);
  if (!coat) {
    BsdfSample s = sample(b.base, wo, u1, u2, mask);
    s.weight *= 1.0f - clearcoat_reflectance(b, wo);
    return s;
  }
  bool pick_coat = true;
  if (base) {
    const float p = coat_probability(b, wo, mask);
    pick_coat = u1 < p;
    u1 = pick_coat ? u1 / p : (u1 - p) / (1.0f - p);  // reuse u1 for the base's own choice
  }
  BsdfSample s;
  if (pick_coat) {
    s = ggx::sample_reflection(b.coat.to_local(wo), b.alpha, u2, one);  // weight G2 / G1
    if (!s) return BsdfSample{};
    s.wi = b.coat.to_world(s.wi);
    s.weight *= clearcoat_reflectance(b, wo);
  } else {
    s = sample(b.base, wo, u1, u2, mask);
  }
  if (!s || !base) return s;
  // the mixture's density and the whole f cos over it
  s.pdf = pdf(b, wo, s.wi, mask);
  if (!(s.pdf > 0.0f)) return BsdfSample{};
  s.weight = eval(b, wo, s.wi, mask) / s.pdf;
  return s;
}

DeltaLobes delta_lobes(const ClearcoatBsdf& b, const Vec3& wo) {
  const float cf = clearcoat_reflectance(b, wo);
  DeltaLobes d = delta_lobes(b.base, wo);
  for (int i = 0; i < d.count; ++i) d.lobes[i].weight *= 1.0f - cf;
  if (!(b.weight > 0.0f) || b.alpha > 0.0f || glm::dot(wo, b.coat.n) <= 0.0f) return d;
  const Vec3 mirror = reflect(wo, b.coat.n);
  for (int i = 0; i < d.count; ++i) {
    // one ray for both layers when they reflect the same way
    if ((d.lobes[i].lobe & lobe::reflection) && d.lobes[i].wi == mirror) {
      d.lobes[i].weight += Rgb(cf);
      return d;
    }
  }
  d.add(mirror, Rgb(cf), lobe::reflection);
  return d;
}

}  // namespace lancer
