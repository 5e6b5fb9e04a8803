// The Whitted integrator: background on miss, ambient + direct light with binary shadows at
// diffuse hits, mirror reflection, and dielectric reflection + refraction weighted by Fresnel.
#include "lancer/render/whitted_integrator.h"

#include "lancer/render/optics.h"
#include "lancer/scene/scene.h"

#include <cmath>

namespace lancer {
namespace {

/// Turns a specular direction computed with the shading normal back to the side of the
/// geometric normal it must leave on; falls back to the geometric normal's mirror direction.
Vec3 keep_on_side(const Vec3& w, const Vec3& fallback, const Vec3& ng, bool above) {
  const float s = glm::dot(w, ng);
  return (above ? s > 0.0f : s < 0.0f) ? w : fallback;
}

float ior_of(const Scene& scene, uint32_t id) { return id == MediumStack::none ? 1.0f : scene.materials[id].ior; }

}  // namespace

WhittedIntegrator::WhittedIntegrator(const Scene& scene, const IntegratorOptions& options)
    : m_scene(scene), m_options(options) {}

void WhittedIntegrator::push(std::vector<PendingRay>& stack, const PendingRay& parent, RayType type,
                             const Ray& ray, const Rgb& weight, const MediumStack& media) const {
  if (max_component(weight) < m_options.min_weight) return;
  stack.push_back({ray, weight, parent.depth + 1, type, media});
}

Rgb WhittedIntegrator::li(const Ray& camera_ray, RayCounts& counts, std::vector<PendingRay>& stack) const {
  Rgb radiance(0.0f);
  stack.clear();
  stack.push_back({camera_ray, Rgb(1.0f), 0, RayType::Camera, {}});
  while (!stack.empty()) {
    PendingRay pr = stack.back();
    stack.pop_back();
    switch (pr.type) {
      case RayType::Camera: ++counts.camera; break;
      case RayType::Reflection: ++counts.reflection; break;
      case RayType::Refraction: ++counts.refraction; break;
    }

    SurfaceInteraction si;
    const bool hit = m_scene.intersect(pr.ray, si);
    // absorption over the segment inside the current medium (Beer-Lambert)
    const uint32_t medium = pr.media.top();
    if (medium != MediumStack::none) {
      const Rgb& sigma = m_scene.materials[medium].sigma_a;
      if (max_component(sigma) > 0.0f) {
        const float dist = hit ? si.t * glm::length(pr.ray.d) : std::numeric_limits<float>::infinity();
        pr.weight *= glm::exp(-sigma * dist);
      }
    }
    if (!hit) {
      radiance += pr.weight * m_scene.render.background;
      continue;
    }

    const Material& m = m_scene.materials[si.material];
    const Vec3 wo = -glm::normalize(pr.ray.d);
    radiance += pr.weight * m.ambient;

    if (m.kind == MaterialKind::Dielectric) {
      if (pr.depth < m_options.max_depth) scatter_dielectric(pr, si, wo, stack);
      continue;
    }
    // opaque surfaces are shaded on the side the ray arrives from
    if (glm::dot(si.ng, wo) < 0.0f) {
      if (!m.two_sided) continue;
      si.ng = -si.ng;
      si.ns = -si.ns;
    }
    if (m.kind == MaterialKind::Diffuse) {
      radiance += pr.weight * direct_light(si, m, wo, counts);
    } else if (m.kind == MaterialKind::Mirror && pr.depth < m_options.max_depth) {
      const Vec3 wr = keep_on_side(reflect(wo, si.ns), reflect(wo, si.ng), si.ng, true);
      const Rgb f = fresnel_schlick(m.reflectance, glm::dot(si.ns, wo));
      push(stack, pr, RayType::Reflection, spawn_ray(si, wr, m_options.offset), pr.weight * f, pr.media);
    }
  }
  return radiance;
}

Rgb WhittedIntegrator::direct_light(const SurfaceInteraction& si, const Material& m, const Vec3& wo,
                                    RayCounts& counts) const {
  Rgb sum(0.0f);
  const bool highlight = m.exponent > 0.0f && max_component(m.specular) > 0.0f;
  const Rgb albedo = m.albedo_texture < 0 ? m.albedo : m.albedo * eval_texture(m_scene.textures[size_t(m.albedo_texture)], si.uv);
  for (const RenderLight& light : m_scene.render_lights()) {
    const LightSample ls = sample_light(light, si.p);
    const float cos_s = glm::dot(si.ns, ls.wi);
    if (cos_s <= 0.0f || glm::dot(si.ng, ls.wi) <= 0.0f || max_component(ls.irradiance) <= 0.0f) continue;
    const Ray shadow = ls.at_infinity ? spawn_ray(si, ls.wi, m_options.offset)
                                      : spawn_ray_to(si, ls.target, m_options.offset);
    ++counts.shadow;
    if (m_scene.occluded(shadow)) continue;
    Rgb f = albedo * inv_pi;
    if (highlight) {
      // normalised Blinn-Phong: (e + 8) / (8 pi) (n.h)^e keeps the lobe's energy bounded
      const Vec3 h = glm::normalize(wo + ls.wi);
      f += m.specular * ((m.exponent + 8.0f) / (8.0f * pi) * std::pow(std::max(0.0f, glm::dot(si.ns, h)), m.exponent));
    }
    sum += f * ls.irradiance * cos_s;
  }
  return sum;
}

void WhittedIntegrator::scatter_dielectric(const PendingRay& in, const SurfaceInteraction& si, const Vec3& wo,
                                           std::vector<PendingRay>& stack) const {
  const bool entering = glm::dot(si.ng, wo) > 0.0f;
  const Vec3 ng = entering ? si.ng : -si.ng;  // on the side of wo
  const Vec3 ns = entering ? si.ns : -si.ns;
  MediumStack inside = in.media;
  float eta_i, eta_t;
  if (entering) {
    eta_i = ior_of(m_scene, in.media.top());
    eta_t = m_scene.materials[si.material].ior;
    inside.push(si.material);
  } else {
    eta_i = m_scene.materials[si.material].ior;
    inside.remove(si.material);
    eta_t = ior_of(m_scene, inside.top());
  }
  // with an interpolated normal the incident direction may be below ns: use ng then
  const Vec3 n = glm::dot(ns, wo) > 0.0f ? ns : ng;
  const float cos_i = glm::dot(n, wo);
  Vec3 wt(0.0f);
  float cos_t = 0.0f;
  const bool transmits = refract(wo, n, eta_i / eta_t, wt, cos_t);
  const float fr = transmits ? fresnel_dielectric(cos_i, cos_t, eta_i, eta_t) : 1.0f;

  const Vec3 wr = keep_on_side(reflect(wo, n), reflect(wo, ng), ng, true);
  push(stack, in, RayType::Reflection, spawn_ray(si, wr, m_options.offset), in.weight * fr, in.media);
  if (transmits) {
    Vec3 wt_fixed = wt;
    if (glm::dot(wt, ng) >= 0.0f) {
      Vec3 wg(0.0f);
      float cg = 0.0f;
      wt_fixed = refract(wo, ng, eta_i / eta_t, wg, cg) ? wg : -ng;
    }
    push(stack, in, RayType::Refraction, spawn_ray(si, glm::normalize(wt_fixed), m_options.offset), in.weight * (1.0f - fr), inside);
  }
}

}  // namespace lancer
