// The Whitted integrator: background on miss, emission + ambient + direct light with binary
// shadows, mirror reflection, and Fresnel-weighted reflection + refraction at interfaces.
#include "lancer/render/whitted_integrator.h"

#include "lancer/render/gltf_brdf.h"
#include "lancer/render/normal_map.h"
#include "lancer/render/optics.h"
#include "lancer/scene/scene.h"

#include <algorithm>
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

bool is_interface(const Material& m) {
  return m.kind == MaterialKind::Dielectric || (m.kind == MaterialKind::Pbr && m.transmission > 0.0f);
}

}  // namespace

WhittedIntegrator::WhittedIntegrator(const Scene& scene, const IntegratorOptions& options)
    : m_scene(scene), m_options(options) {}

void WhittedIntegrator::push(std::vector<PendingRay>& stack, const PendingRay& parent, RayType type,
                             const Ray& ray, const Rgb& weight, const MediumStack& media, int depth_step) const {
  if (max_component(weight) < m_options.min_weight) return;
  stack.push_back({ray, weight, parent.depth + depth_step, type, media});
}

Rgb WhittedIntegrator::li(const Ray& camera_ray, Sampler& sampler, RayCounts& counts, std::vector<PendingRay>& stack) const {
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
    shade(pr, si, m, wo, sampler, radiance, counts, stack);
  }
  return radiance;
}

void WhittedIntegrator::shade(const PendingRay& pr, SurfaceInteraction& si, const Material& m, const Vec3& wo,
                              Sampler& sampler, Rgb& radiance, RayCounts& counts, std::vector<PendingRay>& stack) const {
  const bool front = glm::dot(si.ng, wo) > 0.0f;
  const bool interface = is_interface(m);
  if (!front && !interface && m.back_face == BackFace::Cull) {
    // an invisible back face: the ray goes on, using no bounce
    push(stack, pr, pr.type, spawn_ray(si, -wo, m_options.offset), pr.weight, pr.media, 0);
    return;
  }
  if (front || m.back_face == BackFace::Shade) {
    Rgb emission = m.emission;
    if (m.emission_texture >= 0) emission *= Rgb(eval_texture(m_scene.textures[size_t(m.emission_texture)], si.uv));
    radiance += pr.weight * (emission + m.ambient);
  }
  if (m.normal_texture >= 0) apply_normal_map(m_scene.textures[size_t(m.normal_texture)], m.normal_scale, si);

  if (interface) {
    InterfaceWeights w;
    if (m.kind == MaterialKind::Pbr) {
      const PbrPoint p = resolve_pbr(m, m_scene.textures, si.uv);
      w.specular = (1.0f - p.metallic) * p.specular;
      w.extra_reflection = p.metallic * fresnel_schlick(p.base_color, std::abs(glm::dot(si.ns, wo)));
      w.transmission = (1.0f - p.metallic) * p.transmission * p.base_color;
      w.thin = m.thin_walled;
      if (p.transmission < 1.0f) {
        // the opaque remainder of a partly transmissive surface, lit from the side of wo
        SurfaceInteraction lit = si;
        if (!front) lit.ng = -lit.ng, lit.ns = -lit.ns;
        radiance += pr.weight * direct_light(lit, sampler, counts, [&](const Vec3& wi) { return gltf_brdf_cos(p, lit.ns, wo, wi); });
      }
    }
    if (pr.depth < m_options.max_depth) scatter_interface(pr, si, wo, w, stack);
    return;
  }

  // opaque surfaces are shaded on the side the ray arrives from
  if (!front) {
    if (m.back_face == BackFace::Black) return;
    si.ng = -si.ng;
    si.ns = -si.ns;
  }
  const bool can_bounce = pr.depth < m_options.max_depth;
  switch (m.kind) {
    case MaterialKind::Diffuse: {
      Rgb albedo = m.albedo;
      if (m.albedo_texture >= 0) albedo *= Rgb(eval_texture(m_scene.textures[size_t(m.albedo_texture)], si.uv));
      const bool highlight = m.exponent > 0.0f && max_component(m.specular) > 0.0f;
      radiance += pr.weight * direct_light(si, sampler, counts, [&](const Vec3& wi) {
        Rgb f = albedo * inv_pi;
        if (highlight) {
          // normalised Blinn-Phong: (e + 8) / (8 pi) (n.h)^e keeps the lobe's energy bounded
          const Vec3 h = glm::normalize(wo + wi);
          f += m.specular * ((m.exponent + 8.0f) / (8.0f * pi) * std::pow(std::max(0.0f, glm::dot(si.ns, h)), m.exponent));
        }
        return f * glm::dot(si.ns, wi);
      });
      break;
    }
    case MaterialKind::Mirror:
      if (can_bounce) {
        const Vec3 wr = keep_on_side(reflect(wo, si.ns), reflect(wo, si.ng), si.ng, true);
        const Rgb f = fresnel_schlick(m.reflectance, glm::dot(si.ns, wo));
        push(stack, pr, RayType::Reflection, spawn_ray(si, wr, m_options.offset), pr.weight * f, pr.media);
      }
      break;
    case MaterialKind::Pbr: {
      const PbrPoint p = resolve_pbr(m, m_scene.textures, si.uv);
      radiance += pr.weight * direct_light(si, sampler, counts, [&](const Vec3& wi) { return gltf_brdf_cos(p, si.ns, wo, wi); });
      if (p.roughness < smooth_roughness && can_bounce) {
        const float cos_o = std::max(0.0f, glm::dot(si.ns, wo));
        const Rgb f = (1.0f - p.metallic) * p.specular * dielectric_fresnel(p, cos_o) +
                      p.metallic * fresnel_schlick(p.base_color, cos_o);
        const Vec3 wr = keep_on_side(reflect(wo, si.ns), reflect(wo, si.ng), si.ng, true);
        push(stack, pr, RayType::Reflection, spawn_ray(si, wr, m_options.offset), pr.weight * f, pr.media);
      }
      break;
    }
    case MaterialKind::Dielectric: break;  // handled as an interface above
  }
}

template <typename BrdfCos>
Rgb WhittedIntegrator::emitter_light(const SurfaceInteraction& si, const Emitter& e, float pick_pdf, float u_pick,
                                     uint32_t dim, uint32_t j, uint32_t n, Sampler& sampler, RayCounts& counts,
                                     const BrdfCos& brdf_cos) const {
  EmitterSample ls;
  if (!sample_emitter(e, m_scene.textures, si.p, sampler.get_2d_at(dim, j, n), u_pick, m_options.light_sampling, ls)) {
    return Rgb(0.0f);
  }
  if (glm::dot(si.ns, ls.wi) <= 0.0f || glm::dot(si.ng, ls.wi) <= 0.0f) return Rgb(0.0f);
  const Rgb f = brdf_cos(ls.wi);
  if (max_component(f) <= 0.0f) return Rgb(0.0f);
  // the shadow ray joins two offset points: off the shading point and off the light sample
  SurfaceInteraction light_point;
  light_point.p = ls.p;
  light_point.p_error = ls.p_error;
  light_point.ng = ls.n;
  const Vec3 target = offset_ray_origin(light_point, si.p - ls.p, m_options.offset);
  ++counts.shadow;
  if (m_scene.occluded(spawn_ray_to(si, target, m_options.offset))) return Rgb(0.0f);
  return f * ls.radiance / (ls.pdf * pick_pdf);
}

template <typename BrdfCos>
Rgb WhittedIntegrator::direct_light(const SurfaceInteraction& si, Sampler& sampler, RayCounts& counts,
                                    const BrdfCos& brdf_cos) const {
  Rgb sum(0.0f);
  const std::vector<Emitter>& emitters = m_scene.emitters();
  if (!emitters.empty() && m_options.light_samples > 0) {
    const uint32_t n = uint32_t(m_options.light_samples);
    const uint32_t dim = sampler.next_dimension(), dim_pick = sampler.next_dimension();
    if (emitters.size() <= size_t(m_options.max_separate_emitters)) {
      // every light gets n samples, stratified over it (a separate pattern per light)
      for (size_t k = 0; k < emitters.size(); ++k) {
        const uint32_t dk = k == 0 ? dim : sampler.next_dimension();
        Rgb light(0.0f);
        for (uint32_t j = 0; j < n; ++j) {
          light += emitter_light(si, emitters[k], 1.0f, sampler.get_1d_at(dim_pick, j, n), dk, j, n, sampler, counts, brdf_cos);
        }
        sum += light / float(n);
      }
    } else {
      // n samples in total; each picks a light by power
      const std::vector<float>& cdf = m_scene.emitter_power_cdf();
      Rgb light(0.0f);
      for (uint32_t j = 0; j < n; ++j) {
        const float u = sampler.get_1d_at(dim_pick, j, n);
        const size_t k = std::min(size_t(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin()), emitters.size() - 1);
        const float pick = cdf[k] - (k ? cdf[k - 1] : 0.0f);
        // reuse u within the chosen light's CDF interval for the triangle choice
        const float u_within = std::clamp((u - (k ? cdf[k - 1] : 0.0f)) / pick, 0.0f, 0x1.fffffep-1f);
        light += emitter_light(si, emitters[k], pick, u_within, dim, j, n, sampler, counts, brdf_cos);
      }
      sum += light / float(n);
    }
  }
  for (const RenderLight& light : m_scene.render_lights()) {
    const LightSample ls = sample_light(light, si.p);
    if (glm::dot(si.ns, ls.wi) <= 0.0f || glm::dot(si.ng, ls.wi) <= 0.0f || max_component(ls.irradiance) <= 0.0f) continue;
    const Rgb f = brdf_cos(ls.wi);
    if (max_component(f) <= 0.0f) continue;
    const Ray shadow = ls.at_infinity ? spawn_ray(si, ls.wi, m_options.offset)
                                      : spawn_ray_to(si, ls.target, m_options.offset);
    ++counts.shadow;
    if (m_scene.occluded(shadow)) continue;
    sum += f * ls.irradiance;
  }
  return sum;
}

void WhittedIntegrator::scatter_interface(const PendingRay& in, const SurfaceInteraction& si, const Vec3& wo,
                                          const InterfaceWeights& w, std::vector<PendingRay>& stack) const {
  const bool entering = glm::dot(si.ng, wo) > 0.0f;
  const Vec3 ng = entering ? si.ng : -si.ng;  // on the side of wo
  const Vec3 ns = entering ? si.ns : -si.ns;
  const float ior = m_scene.materials[si.material].ior;
  MediumStack inside = in.media;
  float eta_i, eta_t;
  if (w.thin) {
    eta_i = 1.0f;  // a thin wall reflects like a single interface seen from outside
    eta_t = ior;
  } else if (entering) {
    eta_i = ior_of(m_scene, in.media.top());
    eta_t = ior;
    inside.push(si.material);
  } else {
    eta_i = ior;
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
  push(stack, in, RayType::Reflection, spawn_ray(si, wr, m_options.offset), in.weight * (w.specular * fr + w.extra_reflection),
       in.media);
  if (!transmits) return;
  if (w.thin) {
    push(stack, in, RayType::Refraction, spawn_ray(si, -wo, m_options.offset), in.weight * (1.0f - w.specular * fr) * w.transmission,
         in.media);
    return;
  }
  if (glm::dot(wt, ng) >= 0.0f) {
    Vec3 wg(0.0f);
    float cg = 0.0f;
    wt = refract(wo, ng, eta_i / eta_t, wg, cg) ? wg : -ng;
  }
  push(stack, in, RayType::Refraction, spawn_ray(si, glm::normalize(wt), m_options.offset),
       in.weight * (1.0f - w.specular * fr) * w.transmission, inside);
}

}  // namespace lancer
