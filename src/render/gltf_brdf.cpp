// glTF metallic-roughness BRDF evaluation.
#include "lancer/render/gltf_brdf.h"

#include "lancer/render/optics.h"

#include <algorithm>
#include <cmath>

namespace lancer {

PbrPoint resolve_pbr(const Material& m, const std::vector<Texture>& textures, const SurfaceInteraction& si) {
  PbrPoint p;
  p.base_color = m.albedo * Rgb(si.color);
  if (m.albedo_texture >= 0) p.base_color *= Rgb(eval_texture(textures[size_t(m.albedo_texture)], si.uv_of(m.albedo_uv)));
  p.metallic = m.metallic;
  p.roughness = m.roughness;
  if (m.metallic_roughness_texture >= 0) {
    const Vec4 mr = eval_texture(textures[size_t(m.metallic_roughness_texture)], si.uv_of(m.metallic_roughness_uv));
    p.metallic *= mr.b;
    p.roughness *= mr.g;
  }
  p.metallic = std::clamp(p.metallic, 0.0f, 1.0f);
  p.roughness = std::clamp(p.roughness, 0.0f, 1.0f);
  p.alpha = std::max(p.roughness * p.roughness, 1e-4f);
  const float r = (m.ior - 1.0f) / (m.ior + 1.0f);
  p.dielectric_f0 = glm::min(Rgb(r * r) * m.specular_color, Rgb(1.0f));
  p.specular = m.specular_factor;
  p.transmission = m.transmission;
  if (m.transmission_texture >= 0) p.transmission *= eval_texture(textures[size_t(m.transmission_texture)], si.uv_of(m.transmission_uv)).r;
  return p;
}

Rgb dielectric_fresnel(const PbrPoint& p, float cos_theta) {
  const float m = 1.0f - std::clamp(cos_theta, 0.0f, 1.0f);
  const float m5 = m * m * m * m * m;
  return p.dielectric_f0 + (Rgb(1.0f) - p.dielectric_f0) * m5;
}

float ggx_d(float n_dot_h, float alpha) {
  if (n_dot_h <= 0.0f) return 0.0f;
  const float a2 = alpha * alpha;
  const float d = n_dot_h * n_dot_h * (a2 - 1.0f) + 1.0f;
  return a2 / (pi * d * d);
}

float smith_v(float n_dot_l, float n_dot_v, float alpha) {
  const float a2 = alpha * alpha;
  const float gl = n_dot_v * std::sqrt(n_dot_l * n_dot_l * (1.0f - a2) + a2);
  const float gv = n_dot_l * std::sqrt(n_dot_v * n_dot_v * (1.0f - a2) + a2);
  const float denom = gl + gv;
  return denom > 0.0f ? 0.5f / denom : 0.0f;
}

Rgb gltf_specular_fresnel(const PbrPoint& p, float cos_theta) {
  return (1.0f - p.metallic) * p.specular * dielectric_fresnel(p, cos_theta) +
         p.metallic * fresnel_schlick(p.base_color, cos_theta);
}

BrdfParts gltf_brdf_parts(const PbrPoint& p, const Vec3& n, const Vec3& wo, const Vec3& wi) {
  const float n_dot_l = glm::dot(n, wi), n_dot_v = glm::dot(n, wo);
  if (n_dot_l <= 0.0f || n_dot_v <= 0.0f) return {};
  const Vec3 h = glm::normalize(wo + wi);
  const float v_dot_h = std::max(0.0f, glm::dot(wo, h));
  // a delta lobe has no direct highlight: it is traced as a specular ray instead
  const float spec_brdf = p.roughness < smooth_roughness ? 0.0f : ggx_d(glm::dot(n, h), p.alpha) * smith_v(n_dot_l, n_dot_v, p.alpha);
  const Rgb fr = dielectric_fresnel(p, v_dot_h);
  const Rgb diffuse = p.base_color * inv_pi * (1.0f - p.transmission);
  BrdfParts out;
  out.diffuse = (1.0f - p.metallic) * (1.0f - p.specular * max_component(fr)) * diffuse * n_dot_l;
  out.specular = gltf_specular_fresnel(p, v_dot_h) * (spec_brdf * n_dot_l);
  return out;
}

}  // namespace lancer
