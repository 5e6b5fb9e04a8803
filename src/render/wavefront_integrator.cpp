// The wavefront integrator: per batch, extension rays depth by depth in packets, then every
// shading point's light samples and one stream of shadow packets, then each path's sum.
#include "lancer/render/wavefront_integrator.h"

#include "lancer/light/area_emission.h"
#include "lancer/light/light.h"
#include "lancer/render/medium_crossing.h"
#include "lancer/render/surface_bsdf.h"
#include "lancer/scene/scene.h"

#include <algorithm>
#include <cmath>

namespace lancer {

std::string wavefront_unsupported(const Scene& scene, bool recording) {
  // moving geometry: Embree's packet kernels interpolate motion with other rounding than single rays
  if (scene.has_motion()) return "motion blur";
  if (recording) return "ray recording (bench --trace-only)";
  return {};
}

WavefrontIntegrator::WavefrontIntegrator(const Scene& scene, const IntegratorOptions& options)
    : m_scene(scene), m_options(options), m_recursive(scene, options) {
  // what direct_light() draws: a light and a pick dimension, and one more per further area light
  // sampled separately
  const size_t area = scene.area_lights().size();
  if (area > 0 && options.light_samples > 0) {
    m_direct_dimensions = 2 + (area <= size_t(options.max_separate_emitters) ? uint32_t(area - 1) : 0u);
  }
}

int32_t WavefrontIntegrator::add_node(int32_t parent) {
  const int32_t id = int32_t(m_nodes.size());
  m_nodes.emplace_back();
  if (parent >= 0) {
    Node& p = m_nodes[size_t(parent)];
    if (p.last_child < 0) {
      p.first_child = id;
    } else {
      m_nodes[size_t(p.last_child)].next_sibling = id;
    }
    p.last_child = id;
  }
  return id;
}

void WavefrontIntegrator::push_rays(const Queued& q, std::vector<Queued>& next) {
  // m_spawned holds what the recursive integrator's push() kept, in its order
  for (PendingRay& r : m_spawned) next.push_back({std::move(r), q.path, add_node(q.node)});
  m_spawned.clear();
}

void WavefrontIntegrator::render(const CameraSample* samples, int n, Sampler& sampler, RayCounts& counts, Rgb* radiance,
                                 PrimaryHit* primary) {
  m_paths.assign(size_t(n), Path{});
  m_nodes.clear();
  m_directs.clear();
  m_deferred.clear();
  m_slots.clear();
  m_shadow.clear();
  m_current.clear();
  m_recursive.m_truncated = 0.0;
  for (int i = 0; i < n; ++i) {
    if (primary) primary[i] = PrimaryHit{};
    PendingRay camera;
    camera.ray = samples[i].ray;
    camera.media = m_scene.camera_media();
    sampler.start(samples[i].px, samples[i].py, samples[i].sample);
    camera.key = sampler.sample_key();
    m_paths[size_t(i)].root = add_node(-1);
    m_current.push_back({camera, i, m_paths[size_t(i)].root});
  }

  // extension rays, one depth (or one continuation step) at a time
  bool camera_rays = true;
  while (!m_current.empty()) {
    m_hits.clear();
    for (const Queued& q : m_current) m_hits.rays.push_back(q.pr.ray);
    m_hits.trace(m_scene.accel(), camera_rays);
    m_next.clear();
    for (size_t k = 0; k < m_current.size(); ++k) {
      Queued& q = m_current[k];
      Path& path = m_paths[size_t(q.path)];
      if (path.fallback) continue;
      const bool hit = m_hits.hit[k] != 0;
      if (camera_rays) {
        path.first_hit = hit;
        path.hit = m_hits.hits[k];
      }
      switch (q.pr.type) {
        case RayType::Camera: ++counts.camera; break;
        case RayType::Reflection: ++counts.reflection; break;
        case RayType::Refraction: ++counts.refraction; break;
      }
      SurfaceInteraction si;
      if (hit) m_scene.interaction(q.pr.ray, m_hits.hits[k], si);
      // Beer-Lambert over the segment, as the recursive integrator
      const uint32_t medium = q.pr.media.top();
      if (medium != MediumStack::none) {
        const Rgb& sigma = m_scene.materials[medium].sigma_a;
        if (max_component(sigma) > 0.0f) {
          if (hit) {
            q.pr.weight *= glm::exp(-sigma * (si.t * glm::length(q.pr.ray.d)));
          } else {
            for (int c = 0; c < 3; ++c) q.pr.weight[c] = sigma[c] > 0.0f ? 0.0f : q.pr.weight[c];
          }
        }
      }
      if (!hit) {
        m_nodes[size_t(q.node)].emitted = q.pr.weight * m_recursive.escaped_radiance(q.pr);
        continue;
      }
      shade(q, si, samples[q.path], sampler, primary ? primary + q.path : nullptr, m_next);
    }
    camera_rays = false;
    std::swap(m_current, m_next);
  }
  counts.truncated_weight += m_recursive.m_truncated;

  // direct light: each shading point's draws start where the depth-first order puts them
  for (const Path& path : m_paths)
    if (!path.fallback) assign_dimensions(path);
  for (Direct& d : m_directs) {
    if (d.deferred < 0 || m_paths[size_t(d.path)].fallback) continue;
    const CameraSample& c = samples[d.path];
    sampler.start(c.px, c.py, c.sample);
    sampler.seek(d.dimension);
    const Deferred& e = m_deferred[size_t(d.deferred)];
    d.first_slot = queue_light_samples(e.sp, e.bsdf, e.lobe_count, sampler);
  }
  counts.shadow += m_shadow.rays.size();
  m_shadow.trace(m_scene.accel());
  for (size_t i = 0; i < m_shadow.rays.size(); ++i)
    if (m_shadow.blocked[i]) m_slots[m_shadow.owner[i]] = Rgb(0.0f);
  for (const Direct& d : m_directs) {
    if (m_paths[size_t(d.path)].fallback) continue;
    m_nodes[size_t(d.node)].direct_term = d.weight * sum_light_samples(d);
  }

  for (int i = 0; i < n; ++i) {
    const Path& path = m_paths[size_t(i)];
    if (!path.fallback) {
      radiance[i] = path_radiance(path);
      continue;
    }
    ++counts.recursive_paths;
    const CameraSample& c = samples[i];
    sampler.start(c.px, c.py, c.sample);
    radiance[i] = m_recursive.li_from_hit(c.ray, path.first_hit ? &path.hit : nullptr, sampler, counts, m_fallback_stack,
                                          primary ? primary + i : nullptr);
  }
}

void WavefrontIntegrator::shade(const Queued& q, const SurfaceInteraction& si, const CameraSample& c, Sampler& sampler,
                                PrimaryHit* primary, std::vector<Queued>& next) {
  // BasicWhittedIntegrator::shade, with the direct light deferred and glossy scattering handed
  // to the recursive integrator
  const PendingRay& pr = q.pr;
  const Material& m = m_scene.materials[si.material];
  const ShadingPoint sp = make_shading_point(si, -glm::normalize(pr.ray.d), m, m_scene.textures, m_options.terminator_fix);
  auto record_primary = [&](const Rgb& albedo) {
    if (!primary || primary->hit || pr.type != RayType::Camera) return;
    primary->hit = true;
    primary->albedo = albedo;
    primary->normal = sp.ns;
    primary->p = sp.si.p;
  };
  auto continuation = [&](const MediumStack& media) {
    PendingRay p = pr;
    p.ray = spawn_ray(sp.si, -sp.wo, m_options.offset);
    p.media = media;
    m_recursive.push(m_spawned, std::move(p));
    push_rays(q, next);
  };
  const bool passes_light = transmissive(m);
  if (!sp.front && !passes_light && m.back_face == BackFace::Cull) {
    continuation(pr.media);
    return;
  }
  if (sp.front || m.back_face == BackFace::Shade) {
    Rgb emission = emitted_radiance(m.emission, m.emission_texture, m_scene.textures, sp.si.uv_of(m.emission_uv));
    if (m.emits()) {
      emission *= m_recursive.light_mis_weight(pr, m_scene.light_of_object(sp.si.object), &sp.si) *
                  clearcoat_transmittance(m, sp, m_scene.textures);
    }
    m_nodes[size_t(q.node)].emitted = pr.weight * (emission + m.ambient);
  }
  if (!sp.front && !passes_light && m.back_face == BackFace::Black) {
    record_primary(Rgb(0.0f));
    return;
  }
  float eta = 1.0f;
  MediumStack beyond = pr.media;
  if (is_medium_boundary(m)) {
    const MediumCrossing c = cross_boundary(m_scene.materials, pr.media, sp.si.material, sp.front);
    if (!c.real) {
      continuation(c.after);
      return;
    }
    eta = c.eta_t / c.eta_i;
    beyond = c.after;
  }
  const Bsdf bsdf = make_bsdf(m, sp, m_scene.textures, eta);
  if (primary) record_primary(albedo_of(bsdf));
  const uint8_t lobes_here = lobes(bsdf);
  const bool can_bounce = pr.depth < m_options.max_depth;
  if ((lobes_here & lobe::glossy) && can_bounce) {
    // glossy lobes draw their directions from the sampler, which makes the path's tree (and so
    // its later vertices' dimensions) depend on them: not yet in the wavefront
    m_paths[size_t(q.path)].fallback = true;
    return;
  }
  if (lobes_here & (lobe::diffuse | lobe::glossy)) {
    m_nodes[size_t(q.node)].direct = int32_t(m_directs.size());
    Direct d{pr.weight, q.path, q.node};
    if (pr.type == RayType::Camera || m_direct_dimensions == 0) {
      // nothing before it on the path draws light samples (a camera ray or its continuations), or
      // light samples draw nothing: its dimensions are known now, so no need to keep the point
      sampler.start(c.px, c.py, c.sample);
      d.first_slot = queue_light_samples(sp, bsdf, 0.0f, sampler);
    } else {
      d.deferred = int32_t(m_deferred.size());
      m_deferred.push_back({sp, bsdf, 0.0f});
    }
    m_directs.push_back(d);
  }
  if (!can_bounce) {
    const DeltaLobes d = delta_lobes(bsdf, sp.to_local(sp.wo));
    for (int i = 0; i < d.count; ++i) {
      m_recursive.m_truncated +=
          m_recursive.image_share(pr.weight * d.lobes[i].weight, d.lobes[i].lobe & lobe::transmission ? beyond : pr.media);
    }
    return;
  }
  if (lobes_here & lobe::delta) {
    m_recursive.scatter_delta(pr, sp, bsdf, beyond, eta, m_spawned);
    push_rays(q, next);
  }
}

void WavefrontIntegrator::assign_dimensions(const Path& path) {
  // the recursive integrator's stack order: a vertex, then its children last pushed first
  uint32_t dimension = Sampler::first_free_dimension;
  m_stack.clear();
  m_stack.push_back(path.root);
  while (!m_stack.empty()) {
    const Node& node = m_nodes[size_t(m_stack.back())];
    m_stack.pop_back();
    if (node.direct >= 0) {
      Direct& d = m_directs[size_t(node.direct)];
      // a point drawn at shading time was at first_free_dimension, where this walk finds it
      if (d.deferred >= 0) d.dimension = dimension;
      dimension += m_direct_dimensions;
    }
    for (int32_t c = node.first_child; c >= 0; c = m_nodes[size_t(c)].next_sibling) m_stack.push_back(c);
  }
}

Rgb WavefrontIntegrator::path_radiance(const Path& path) const {
  // the terms in the order the recursive integrator adds them
  Rgb sum(0.0f);
  std::vector<int32_t>& stack = const_cast<std::vector<int32_t>&>(m_stack);
  stack.clear();
  stack.push_back(path.root);
  while (!stack.empty()) {
    const Node& node = m_nodes[size_t(stack.back())];
    stack.pop_back();
    sum += node.emitted;
    if (node.direct >= 0) sum += node.direct_term;
    for (int32_t c = node.first_child; c >= 0; c = m_nodes[size_t(c)].next_sibling) stack.push_back(c);
  }
  return sum;
}

uint32_t WavefrontIntegrator::queue_light_samples(const ShadingPoint& sp, const Bsdf& bsdf, float lobe_count, Sampler& sampler) {
  // direct_light()'s loop: one slot per light sample in its order, a shadow query for each that
  // brings light; sum_light_samples() adds the slots as direct_light() adds the contributions
  const uint32_t first_slot = uint32_t(m_slots.size());
  auto slot = [&](const LightSample& ls, float pick, float lobe_count) {
    const uint32_t index = uint32_t(m_slots.size());
    m_slots.push_back(Rgb(0.0f));
    if (!ls) return;
    Ray shadow;
    if (m_recursive.shadow_query(sp, bsdf, ls, pick, lobe_count, shadow, m_slots.back())) m_shadow.push(shadow, index);
  };
  const std::vector<RenderLight>& lights = m_scene.render_lights();
  const std::vector<uint32_t>& area = m_scene.area_lights();
  const Vec3& x = sp.si.p;
  const LightSampling strategy = m_options.light_sampling;
  if (!area.empty() && m_options.light_samples > 0) {
    const uint32_t n = uint32_t(m_options.light_samples);
    const uint32_t dim = sampler.next_dimension(), dim_pick = sampler.next_dimension();
    if (area.size() <= size_t(m_options.max_separate_emitters)) {
      for (size_t k = 0; k < area.size(); ++k) {
        const RenderLight& light = lights[area[k]];
        const uint32_t dk = k == 0 ? dim : sampler.next_dimension();
        const bool mesh = std::holds_alternative<TriangleMeshLight>(light);
        for (uint32_t j = 0; j < n; ++j) {
          const float u_pick = mesh ? sampler.get_1d_at(dim_pick, j, n) : 0.5f;
          slot(sample_light(light, m_scene.textures, x, sampler.get_2d_at(dk, j, n), u_pick, strategy), 1.0f, lobe_count);
        }
      }
    } else {
      const std::vector<float>& cdf = m_scene.area_light_power_cdf();
      for (uint32_t j = 0; j < n; ++j) {
        const float u = sampler.get_1d_at(dim_pick, j, n);
        const size_t k = std::min(size_t(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin()), area.size() - 1);
        const float lo = k ? cdf[k - 1] : 0.0f, pick = cdf[k] - lo;
        const float u_within = std::clamp((u - lo) / pick, 0.0f, 0x1.fffffep-1f);
        slot(sample_light(lights[area[k]], m_scene.textures, x, sampler.get_2d_at(dim, j, n), u_within, strategy), pick,
             lobe_count);
      }
    }
  }
  const size_t delta_count = area.empty() ? lights.size() : area.front();
  for (size_t i = 0; i < delta_count; ++i) {
    const LightSample ls = sample_light(lights[i], m_scene.textures, x, Vec2(0.5f), 0.5f, strategy);
    if (ls && max_component(ls.radiance) > 0.0f) {
      slot(ls, 1.0f, 0.0f);
    } else {
      m_slots.push_back(Rgb(0.0f));
    }
  }
  return first_slot;
}

Rgb WavefrontIntegrator::sum_light_samples(const Direct& d) const {
  // direct_light()'s sums, in its order (a blocked or empty sample adds an exact zero)
  const Rgb* s = m_slots.data() + d.first_slot;
  const std::vector<uint32_t>& area = m_scene.area_lights();
  Rgb sum(0.0f);
  if (!area.empty() && m_options.light_samples > 0) {
    const uint32_t n = uint32_t(m_options.light_samples);
    const size_t groups = area.size() <= size_t(m_options.max_separate_emitters) ? area.size() : 1;
    for (size_t k = 0; k < groups; ++k) {
      Rgb acc(0.0f);
      for (uint32_t j = 0; j < n; ++j) acc += *s++;
      sum += acc / float(n);
    }
  }
  const size_t delta_count = area.empty() ? m_scene.render_lights().size() : area.front();
  for (size_t i = 0; i < delta_count; ++i) sum += *s++;
  return sum;
}

}  // namespace lancer
