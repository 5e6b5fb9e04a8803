// The Whitted integrator: background on miss, emission + ambient + direct light with shadow
// rays, mirror reflection, Fresnel-weighted reflection + refraction at interfaces; glossy lobes
// are sampled (GGX visible normals) and combined with light sampling by the power heuristic.
#include "lancer/render/whitted_integrator.h"

#include "lancer/render/gltf_brdf.h"
#include "lancer/render/microfacet.h"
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

float power_heuristic(float a, float b) { return a * a / (a * a + b * b); }

/// Whether shadow rays leave from Hanika's lifted point (smooth-normal meshes, fix enabled).
bool lifted(const SurfaceInteraction& si) { return si.p_shadow != si.p; }

/// A shadow ray towards a point (or a direction when at_infinity). From a lifted point the ray
/// leaves on the front side of the facet whatever the light's direction: the lift puts the
/// origin on the smooth surface the shading normals describe, above the facet and its
/// neighbours, which is what removes the terminator's steps.
Ray shadow_ray(const SurfaceInteraction& si, const Vec3& target, bool at_infinity, const OffsetPolicy& policy) {
  if (!lifted(si)) return at_infinity ? spawn_ray(si, target, policy) : spawn_ray_to(si, target, policy);
  SurfaceInteraction from = si;
  from.p = si.p_shadow;
  Ray r;
  r.o = offset_ray_origin(from, si.ng, policy);
  r.time = si.time;
  if (at_infinity) {
    r.d = target;
  } else {
    r.d = target - r.o;
    r.tmax = policy.fixed_epsilon > 0.0f ? 1.0f - policy.fixed_epsilon / glm::length(r.d) : 1.0f - gamma_bound(8);
  }
  return r;
}

/// Which media a ray crossing material `id`'s surface goes from and to. A crossing that does not
/// change the highest-priority medium is false: the ray passes on unbent (nested dielectrics).
struct Crossing {
  float eta_i = 1.0f, eta_t = 1.0f;
  MediumStack after;
  bool real = true;
};

Crossing cross(const Scene& scene, const MediumStack& before, uint32_t id, bool entering, bool thin) {
  Crossing c;
  c.after = before;
  const Material& m = scene.materials[id];
  if (thin) {
    c.eta_t = m.ior;  // a thin wall reflects like a single interface seen from outside
    return c;
  }
  if (entering) {
    c.after.push(id, m.priority);
  } else if (before.contains(id)) {
    c.after.remove(id);
  } else {
    // leaving a medium the ray did not know it was in: take it as the medium on this side
    c.eta_i = m.ior;
    c.eta_t = ior_of(scene, before.top());
    return c;
  }
  c.real = before.top() != c.after.top();
  c.eta_i = ior_of(scene, before.top());
  c.eta_t = ior_of(scene, c.after.top());
  return c;
}

/// The normals of an interface turned to the side wo arrives from, and the media crossing it.
struct InterfaceSide {
  Vec3 ng, ns;
  Crossing crossing;
};

InterfaceSide interface_side(const Scene& scene, const PendingRay& in, const SurfaceInteraction& si, const Vec3& wo, bool thin) {
  const bool entering = glm::dot(si.ng, wo) > 0.0f;
  return {entering ? si.ng : -si.ng, entering ? si.ns : -si.ns, cross(scene, in.media, si.material, entering, thin)};
}

/// A shading frame around ns, or around ng when wo is below ns (bumped normals).
ggx::Frame lobe_frame(const Vec3& n_side, const Vec3& g_side, const Vec3& wo) {
  return ggx::Frame(glm::dot(n_side, wo) > 1e-4f ? n_side : g_side);
}

}  // namespace

WhittedIntegrator::WhittedIntegrator(const Scene& scene, const IntegratorOptions& options)
    : m_scene(scene), m_options(options) {}

int WhittedIntegrator::lobe_samples(const PendingRay& pr) const {
  return pr.glossy_split ? 1 : std::max(1, m_options.glossy_samples);
}

void WhittedIntegrator::push(std::vector<PendingRay>& stack, const PendingRay& parent, RayType type,
                             const Ray& ray, const Rgb& weight, const MediumStack& media, int depth_step) const {
  if (max_component(weight) < m_options.min_weight) {
    m_truncated += double(luminance(weight));
    return;
  }
  PendingRay p{ray, weight, parent.depth + depth_step, type, media};
  p.glossy_split = parent.glossy_split;
  if (depth_step == 0) {  // the same ray going on: it keeps its MIS data
    p.mis_density = parent.mis_density;
    p.mis_origin = parent.mis_origin;
  }
  stack.push_back(p);
}

void WhittedIntegrator::push_lobe(std::vector<PendingRay>& stack, const PendingRay& parent, RayType type, const Ray& ray,
                                  const Rgb& weight, const MediumStack& media, float mis_density, const Vec3& origin) const {
  if (max_component(weight) < m_options.min_weight) {
    m_truncated += double(luminance(weight));
    return;
  }
  PendingRay p{ray, weight, parent.depth + 1, type, media};
  p.mis_density = mis_density;
  p.mis_origin = origin;
  p.glossy_split = true;
  stack.push_back(p);
}

Rgb WhittedIntegrator::li(const Ray& camera_ray, Sampler& sampler, RayCounts& counts, std::vector<PendingRay>& stack) const {
  return li_from_hit(camera_ray, nullptr, sampler, counts, stack, false);
}

Rgb WhittedIntegrator::li_from_hit(const Ray& camera_ray, const RawHit* first_hit, Sampler& sampler, RayCounts& counts,
                                   std::vector<PendingRay>& stack) const {
  return li_from_hit(camera_ray, first_hit, sampler, counts, stack, true);
}

Rgb WhittedIntegrator::li_from_hit(const Ray& camera_ray, const RawHit* first_hit, Sampler& sampler, RayCounts& counts,
                                   std::vector<PendingRay>& stack, bool first_known) const {
  Rgb radiance(0.0f);
  m_truncated = 0.0;
  stack.clear();
  stack.push_back({camera_ray, Rgb(1.0f), 0, RayType::Camera, m_scene.camera_media()});
  while (!stack.empty()) {
    PendingRay pr = stack.back();
    stack.pop_back();
    switch (pr.type) {
      case RayType::Camera: ++counts.camera; break;
      case RayType::Reflection: ++counts.reflection; break;
      case RayType::Refraction: ++counts.refraction; break;
    }

    SurfaceInteraction si;
    bool hit;
    if (first_known) {  // the camera ray's query was made by the caller
      first_known = false;
      hit = first_hit != nullptr;
      if (hit) m_scene.interaction(pr.ray, *first_hit, si);
    } else {
      hit = m_scene.intersect(pr.ray, si);
    }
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
  counts.truncated_weight += m_truncated;
  return radiance;
}

float WhittedIntegrator::emission_mis_weight(const PendingRay& pr, const SurfaceInteraction& si) const {
  if (pr.mis_density <= 0.0f || !m_options.glossy_mis || m_options.light_samples <= 0) return 1.0f;
  const int32_t index = m_scene.emitter_of_object(si.object);
  if (index < 0) return 1.0f;
  const std::vector<Emitter>& emitters = m_scene.emitters();
  float pick = 1.0f;
  if (emitters.size() > size_t(m_options.max_separate_emitters)) {
    const std::vector<float>& cdf = m_scene.emitter_power_cdf();
    pick = cdf[size_t(index)] - (index ? cdf[size_t(index) - 1] : 0.0f);
  }
  const float pdf_light = pick * emitter_pdf(emitters[size_t(index)], pr.mis_origin, si.p, si.ng, si.primitive, m_options.light_sampling);
  return power_heuristic(pr.mis_density, float(m_options.light_samples) * pdf_light);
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
    if (m.emission_texture >= 0) emission *= Rgb(eval_texture(m_scene.textures[size_t(m.emission_texture)], si.uv_of(m.emission_uv)));
    if (m.emits()) emission *= emission_mis_weight(pr, si);
    radiance += pr.weight * (emission + m.ambient);
  }
  if (m.normal_texture >= 0) apply_normal_map(m_scene.textures[size_t(m.normal_texture)], si.uv_of(m.normal_uv), m.normal_scale, si);
  const bool can_bounce = pr.depth < m_options.max_depth;

  if (interface) {
    InterfaceWeights w;
    float roughness = m.roughness;
    if (m.kind == MaterialKind::Pbr) {
      const PbrPoint p = resolve_pbr(m, m_scene.textures, si);
      roughness = p.roughness;
      w.specular = (1.0f - p.metallic) * p.specular;
      w.extra_reflection = p.metallic * fresnel_schlick(p.base_color, std::abs(glm::dot(si.ns, wo)));
      w.transmission = (1.0f - p.metallic) * p.transmission * p.base_color;
      w.thin = m.thin_walled;
      if (p.transmission < 1.0f) {
        // the opaque remainder of a partly transmissive surface, lit from the side of wo
        SurfaceInteraction lit = si;
        if (!front) lit.ng = -lit.ng, lit.ns = -lit.ns;
        radiance += pr.weight * direct_light(lit, 0.0f, sampler, counts, [&](const Vec3& wi) {
          return DirectTerms{gltf_brdf_parts(p, lit.ns, wo, wi).diffuse};
        });
      }
    }
    if (!can_bounce) {
      m_truncated += double(luminance(pr.weight * (w.specular + w.extra_reflection + w.transmission) * 0.5f));
      return;
    }
    if (roughness < smooth_roughness) scatter_interface(pr, si, wo, w, stack);
    else scatter_rough_interface(pr, si, wo, w, std::max(roughness * roughness, 1e-4f), sampler, stack);
    return;
  }

  // opaque surfaces are shaded on the side the ray arrives from
  if (!front) {
    if (m.back_face == BackFace::Black) return;
    si.ng = -si.ng;
    si.ns = -si.ns;
    si.p_shadow = si.p;  // the terminator lift is towards the front side only
  }
  if (!m_options.terminator_fix) si.p_shadow = si.p;
  switch (m.kind) {
    case MaterialKind::Diffuse: {
      Rgb albedo = m.albedo;
      if (m.albedo_texture >= 0) albedo *= Rgb(eval_texture(m_scene.textures[size_t(m.albedo_texture)], si.uv));
      const bool highlight = m.exponent > 0.0f && max_component(m.specular) > 0.0f;
      radiance += pr.weight * direct_light(si, 0.0f, sampler, counts, [&](const Vec3& wi) {
        Rgb f = albedo * inv_pi;
        if (highlight) {
          // normalised Blinn-Phong: (e + 8) / (8 pi) (n.h)^e keeps the lobe's energy bounded
          const Vec3 h = glm::normalize(wo + wi);
          f += m.specular * ((m.exponent + 8.0f) / (8.0f * pi) * std::pow(std::max(0.0f, glm::dot(si.ns, h)), m.exponent));
        }
        return DirectTerms{f * glm::dot(si.ns, wi)};
      });
      break;
    }
    case MaterialKind::Mirror: {
      if (m.roughness < smooth_roughness) {
        if (!can_bounce) {
          m_truncated += double(luminance(pr.weight * fresnel_schlick(m.reflectance, glm::dot(si.ns, wo))));
          break;
        }
        const Vec3 wr = keep_on_side(reflect(wo, si.ns), reflect(wo, si.ng), si.ng, true);
        const Rgb f = fresnel_schlick(m.reflectance, glm::dot(si.ns, wo));
        push(stack, pr, RayType::Reflection, spawn_ray(si, wr, m_options.offset), pr.weight * f, pr.media);
        break;
      }
      // a rough conductor: GGX with Schlick Fresnel
      const float alpha = std::max(m.roughness * m.roughness, 1e-4f);
      const ggx::Frame frame = lobe_frame(si.ns, si.ng, wo);
      const Vec3 wo_l = frame.to_local(wo);
      const auto fresnel = [&](float c) { return fresnel_schlick(m.reflectance, c); };
      radiance += pr.weight * direct_light(si, can_bounce ? float(lobe_samples(pr)) : 0.0f, sampler, counts, [&](const Vec3& wi) {
        const Vec3 wi_l = frame.to_local(wi);
        if (wi_l.z <= 0.0f || wo_l.z <= 0.0f) return DirectTerms{};
        const Vec3 h = glm::normalize(wo_l + wi_l);
        DirectTerms t;
        t.glossy = fresnel(glm::dot(wo_l, h)) * (ggx::d(h, alpha) * ggx::g2(wo_l, wi_l, alpha) / (4.0f * wo_l.z));
        t.lobe_pdf = ggx::reflection_pdf(wo_l, wi_l, alpha);
        return t;
      });
      if (can_bounce) scatter_glossy_reflection(pr, si, wo, alpha, fresnel, sampler, stack);
      break;
    }
    case MaterialKind::Pbr: {
      const PbrPoint p = resolve_pbr(m, m_scene.textures, si);
      const bool smooth = p.roughness < smooth_roughness;
      const ggx::Frame frame = lobe_frame(si.ns, si.ng, wo);
      const Vec3 wo_l = frame.to_local(wo);
      const float lobes = !smooth && can_bounce ? float(lobe_samples(pr)) : 0.0f;
      radiance += pr.weight * direct_light(si, lobes, sampler, counts, [&](const Vec3& wi) {
        const BrdfParts b = gltf_brdf_parts(p, si.ns, wo, wi);
        return DirectTerms{b.diffuse, b.specular, smooth ? 0.0f : ggx::reflection_pdf(wo_l, frame.to_local(wi), p.alpha)};
      });
      if (!can_bounce) break;
      if (smooth) {
        const float cos_o = std::max(0.0f, glm::dot(si.ns, wo));
        const Vec3 wr = keep_on_side(reflect(wo, si.ns), reflect(wo, si.ng), si.ng, true);
        push(stack, pr, RayType::Reflection, spawn_ray(si, wr, m_options.offset), pr.weight * gltf_specular_fresnel(p, cos_o),
             pr.media);
      } else {
        scatter_glossy_reflection(pr, si, wo, p.alpha, [&](float c) { return gltf_specular_fresnel(p, c); }, sampler, stack);
      }
      break;
    }
    case MaterialKind::Dielectric: break;  // handled as an interface above
  }
}

template <typename Fresnel>
void WhittedIntegrator::scatter_glossy_reflection(const PendingRay& in, const SurfaceInteraction& si, const Vec3& wo,
                                                  float alpha, const Fresnel& fresnel, Sampler& sampler,
                                                  std::vector<PendingRay>& stack) const {
  const int k = lobe_samples(in);
  const ggx::Frame frame = lobe_frame(si.ns, si.ng, wo);
  const Vec3 wo_l = frame.to_local(wo);
  if (wo_l.z <= 0.0f) return;
  const uint32_t dim = sampler.next_dimension();
  for (int j = 0; j < k; ++j) {
    const Vec3 h = ggx::sample_visible_normal(wo_l, alpha, sampler.get_2d_at(dim, uint32_t(j), uint32_t(k)));
    const Vec3 wi_l = 2.0f * glm::dot(wo_l, h) * h - wo_l;
    if (wi_l.z <= 0.0f) continue;
    const Vec3 wi = glm::normalize(frame.to_world(wi_l));
    if (glm::dot(wi, si.ng) <= 0.0f) continue;
    // f cos / pdf = F G2 / G1 for visible-normal sampling
    const Rgb weight = fresnel(glm::dot(wo_l, h)) * (ggx::g2(wo_l, wi_l, alpha) / ggx::g1(wo_l, alpha) / float(k));
    const float density = float(k) * ggx::reflection_pdf(wo_l, wi_l, alpha);
    push_lobe(stack, in, RayType::Reflection, spawn_ray(si, wi, m_options.offset), in.weight * weight, in.media, density, si.p);
  }
}

template <typename Terms>
Rgb WhittedIntegrator::emitter_light(const SurfaceInteraction& si, const Emitter& e, float pick_pdf, float u_pick,
                                     uint32_t dim, uint32_t j, uint32_t n, float lobe_count, Sampler& sampler,
                                     RayCounts& counts, const Terms& terms) const {
  EmitterSample ls;
  if (!sample_emitter(e, m_scene.textures, si.p, sampler.get_2d_at(dim, j, n), u_pick, m_options.light_sampling, ls)) {
    return Rgb(0.0f);
  }
  if (glm::dot(si.ns, ls.wi) <= 0.0f || (glm::dot(si.ng, ls.wi) <= 0.0f && !lifted(si))) return Rgb(0.0f);
  const DirectTerms t = terms(ls.wi);
  const float pdf_light = ls.pdf * pick_pdf;
  // the glossy part is shared with lobe sampling when the surface samples its lobe
  float w = 1.0f;
  if (lobe_count > 0.0f && t.lobe_pdf > 0.0f) {
    w = m_options.glossy_mis ? power_heuristic(float(m_options.light_samples) * pdf_light, lobe_count * t.lobe_pdf) : 0.0f;
  }
  const Rgb f = t.plain + w * t.glossy;
  if (max_component(f) <= 0.0f) return Rgb(0.0f);
  // the shadow ray joins two offset points: off the shading point and off the light sample
  SurfaceInteraction light_point;
  light_point.p = ls.p;
  light_point.p_error = ls.p_error;
  light_point.ng = ls.n;
  const Vec3 target = offset_ray_origin(light_point, si.p - ls.p, m_options.offset);
  ++counts.shadow;
  if (m_scene.occluded(shadow_ray(si, target, false, m_options.offset))) return Rgb(0.0f);
  return f * ls.radiance / pdf_light;
}

template <typename Terms>
Rgb WhittedIntegrator::direct_light(const SurfaceInteraction& si, float lobe_count, Sampler& sampler, RayCounts& counts,
                                    const Terms& terms) const {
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
          // the pick dimension chooses a triangle of a mesh light; other shapes do not draw it
          const float u_pick = emitters[k].kind == EmitterKind::Triangles ? sampler.get_1d_at(dim_pick, j, n) : 0.5f;
          light += emitter_light(si, emitters[k], 1.0f, u_pick, dk, j, n, lobe_count, sampler, counts, terms);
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
        const float lo = k ? cdf[k - 1] : 0.0f, pick = cdf[k] - lo;
        // reuse u within the chosen light's CDF interval for the triangle choice
        const float u_within = std::clamp((u - lo) / pick, 0.0f, 0x1.fffffep-1f);
        light += emitter_light(si, emitters[k], pick, u_within, dim, j, n, lobe_count, sampler, counts, terms);
      }
      sum += light / float(n);
    }
  }
  for (const RenderLight& light : m_scene.render_lights()) {
    const LightSample ls = sample_light(light, si.p);
    if (glm::dot(si.ns, ls.wi) <= 0.0f || (glm::dot(si.ng, ls.wi) <= 0.0f && !lifted(si)) || max_component(ls.irradiance) <= 0.0f) {
      continue;
    }
    const DirectTerms t = terms(ls.wi);
    const Rgb f = t.plain + t.glossy;  // lobe sampling never finds a delta light
    if (max_component(f) <= 0.0f) continue;
    const Ray shadow = shadow_ray(si, ls.at_infinity ? ls.wi : ls.target, ls.at_infinity, m_options.offset);
    ++counts.shadow;
    if (m_scene.occluded(shadow)) continue;
    sum += f * ls.irradiance;
  }
  return sum;
}

void WhittedIntegrator::scatter_interface(const PendingRay& in, const SurfaceInteraction& si, const Vec3& wo,
                                          const InterfaceWeights& w, std::vector<PendingRay>& stack) const {
  const InterfaceSide side = interface_side(m_scene, in, si, wo, w.thin);
  if (!side.crossing.real) {
    // a crossing that changes no medium: the ray goes on unbent, using no bounce
    push(stack, in, in.type, spawn_ray(si, -wo, m_options.offset), in.weight, side.crossing.after, 0);
    return;
  }
  const Vec3 &ng = side.ng, &ns = side.ns;
  const MediumStack& inside = side.crossing.after;
  const float eta_i = side.crossing.eta_i, eta_t = side.crossing.eta_t;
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

void WhittedIntegrator::scatter_rough_interface(const PendingRay& in, const SurfaceInteraction& si, const Vec3& wo,
                                                const InterfaceWeights& w, float alpha, Sampler& sampler,
                                                std::vector<PendingRay>& stack) const {
  const InterfaceSide side = interface_side(m_scene, in, si, wo, w.thin);
  if (!side.crossing.real) {
    // a crossing that changes no medium: the ray goes on unbent, using no bounce
    push(stack, in, in.type, spawn_ray(si, -wo, m_options.offset), in.weight, side.crossing.after, 0);
    return;
  }
  const Vec3 &ng = side.ng, &ns = side.ns;
  const MediumStack& inside = side.crossing.after;
  const float eta_i = side.crossing.eta_i, eta_t = side.crossing.eta_t;
  const ggx::Frame frame = lobe_frame(ns, ng, wo);
  const Vec3 wo_l = frame.to_local(wo);
  if (wo_l.z <= 0.0f) return;
  const int k = lobe_samples(in);
  const uint32_t dim = sampler.next_dimension(), dim_choice = sampler.next_dimension();
  for (int j = 0; j < k; ++j) {
    // Walter et al. 2007 with visible normals: pick reflection or transmission in proportion
    const Vec3 h = ggx::sample_visible_normal(wo_l, alpha, sampler.get_2d_at(dim, uint32_t(j), uint32_t(k)));
    const float c = glm::dot(wo_l, h);
    Vec3 wt_l(0.0f);
    float cos_t = 0.0f;
    const bool transmits = refract(wo_l, h, eta_i / eta_t, wt_l, cos_t);
    const float fr = transmits ? fresnel_dielectric(c, cos_t, eta_i, eta_t) : 1.0f;
    const Rgb reflect_w = w.specular * fr + w.extra_reflection;
    const Rgb transmit_w = transmits ? (1.0f - w.specular * fr) * w.transmission : Rgb(0.0f);
    const float lr = luminance(reflect_w), lt = luminance(transmit_w);
    if (lr + lt <= 0.0f) continue;
    const float p_reflect = lr / (lr + lt);
    if (sampler.get_1d_at(dim_choice, uint32_t(j), uint32_t(k)) < p_reflect) {
      const Vec3 wi_l = 2.0f * c * h - wo_l;
      if (wi_l.z <= 0.0f) continue;
      const Vec3 wi = glm::normalize(frame.to_world(wi_l));
      if (glm::dot(wi, ng) <= 0.0f) continue;
      const Rgb weight = reflect_w * (ggx::g2(wo_l, wi_l, alpha) / ggx::g1(wo_l, alpha) / (p_reflect * float(k)));
      // rough interfaces are not light-sampled: what their lobe rays hit counts in full
      push_lobe(stack, in, RayType::Reflection, spawn_ray(si, wi, m_options.offset), in.weight * weight, in.media, 0.0f, si.p);
    } else if (w.thin) {
      push_lobe(stack, in, RayType::Refraction, spawn_ray(si, -wo, m_options.offset),
                in.weight * transmit_w / ((1.0f - p_reflect) * float(k)), in.media, 0.0f, si.p);
    } else {
      if (wt_l.z >= 0.0f) continue;
      const Vec3 wi = glm::normalize(frame.to_world(wt_l));
      if (glm::dot(wi, ng) >= 0.0f) continue;
      const Rgb weight = transmit_w * (ggx::g2(wo_l, wt_l, alpha) / ggx::g1(wo_l, alpha) / ((1.0f - p_reflect) * float(k)));
      push_lobe(stack, in, RayType::Refraction, spawn_ray(si, wi, m_options.offset), in.weight * weight, inside, 0.0f, si.p);
    }
  }
}

}  // namespace lancer
