// The Whitted integrator: background on miss, emission + ambient + direct light with shadow
// rays, delta lobes traced by splitting (mirror reflection, Fresnel-weighted reflection and
// refraction; past split_depth one of a dielectric's two, chosen by weight), glossy lobes
// sampled and combined with light sampling by the power heuristic.
#include "lancer/render/whitted_integrator.h"

#include "lancer/bsdf/optics.h"
#include "lancer/core/hash.h"
#include "lancer/light/area_emission.h"
#include "lancer/render/medium_crossing.h"
#include "lancer/render/shading_point.h"
#include "lancer/render/surface_bsdf.h"
#include "lancer/scene/scene.h"

#include <algorithm>
#include <cmath>

namespace lancer {
namespace {

/// A child of ray `parent` one bounce deeper; `branch` tells it from its siblings.
PendingRay child(const PendingRay& parent, RayType type, const Ray& ray, const Rgb& weight, const MediumStack& media,
                 uint32_t branch) {
  PendingRay p;
  p.key = hash_combine(parent.key, branch);
  p.ray = ray;
  p.weight = weight;
  p.depth = parent.depth + 1;
  p.type = type;
  p.media = media;
  p.glossy_split = parent.glossy_split;
  return p;
}

/// The same ray going on past a surface that does not count as a bounce (a culled back face, a
/// boundary that changes no medium); it keeps its MIS data.
PendingRay continuation(const PendingRay& parent, const ShadingPoint& sp, const MediumStack& media, const OffsetPolicy& offset) {
  PendingRay p = parent;
  p.ray = spawn_ray(sp.si, -sp.wo, offset);
  p.media = media;
  return p;
}

}  // namespace

template <class Tap>
BasicWhittedIntegrator<Tap>::BasicWhittedIntegrator(const Scene& scene, const IntegratorOptions& options, Tap tap)
    : m_scene(scene), m_options(options), m_tap(tap) {}

template <class Tap>
int BasicWhittedIntegrator<Tap>::lobe_samples(const PendingRay& pr) const {
  return pr.glossy_split ? 1 : std::max(1, m_options.glossy_samples);
}

template <class Tap>
double BasicWhittedIntegrator<Tap>::image_share(const Rgb& weight, const MediumStack& media) const {
  // radiance weights inside a medium of index eta carry 1 / eta^2 relative to the camera's
  // medium, which they regain when the path leaves it
  auto ior = [&](uint32_t id) { return id == MediumStack::none ? 1.0 : double(m_scene.materials[id].ior); };
  const double eta = ior(media.top()) / ior(m_scene.camera_media().top());
  return double(luminance(weight)) * eta * eta;
}

template <class Tap>
void BasicWhittedIntegrator<Tap>::push(std::vector<PendingRay>& stack, PendingRay ray) const {
  if (max_component(ray.weight) < m_options.min_weight) {
    m_truncated += image_share(ray.weight, ray.media);
    return;
  }
  stack.push_back(std::move(ray));
}

template <class Tap>
Rgb BasicWhittedIntegrator<Tap>::li(const Ray& camera_ray, Sampler& sampler, RayCounts& counts, std::vector<PendingRay>& stack,
                          PrimaryHit* primary) const {
  return trace(camera_ray, nullptr, false, sampler, counts, stack, primary);
}

template <class Tap>
Rgb BasicWhittedIntegrator<Tap>::li_from_hit(const Ray& camera_ray, const RawHit* first_hit, Sampler& sampler, RayCounts& counts,
                                   std::vector<PendingRay>& stack, PrimaryHit* primary) const {
  return trace(camera_ray, first_hit, true, sampler, counts, stack, primary);
}

template <class Tap>
void BasicWhittedIntegrator<Tap>::record_primary(const PendingRay& pr, const ShadingPoint& sp, const Rgb& albedo) const {
  // rays looking through a culled back face or a boundary that changes no medium stay camera rays
  if (!m_primary || m_primary->hit || pr.type != RayType::Camera) return;
  m_primary->hit = true;
  m_primary->albedo = albedo;
  m_primary->normal = sp.ns;
  m_primary->p = sp.si.p;
}

template <class Tap>
Rgb BasicWhittedIntegrator<Tap>::trace(const Ray& camera_ray, const RawHit* first_hit, bool first_known, Sampler& sampler,
                             RayCounts& counts, std::vector<PendingRay>& stack, PrimaryHit* primary) const {
  Rgb radiance(0.0f);
  m_truncated = 0.0;
  m_primary = primary;
  if (primary) *primary = PrimaryHit{};
  stack.clear();
  PendingRay camera;
  camera.ray = camera_ray;
  camera.media = m_scene.camera_media();
  camera.key = sampler.sample_key();
  stack.push_back(camera);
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
      m_tap.intersect(pr.ray);
      hit = m_scene.intersect(pr.ray, si);
    }
    // absorption over the segment inside the current medium (Beer-Lambert); a ray that escapes
    // inside an absorbing medium keeps only the channels it absorbs nothing of
    const uint32_t medium = pr.media.top();
    if (medium != MediumStack::none) {
      const Rgb& sigma = m_scene.materials[medium].sigma_a;
      if (max_component(sigma) > 0.0f) {
        if (hit) {
          pr.weight *= glm::exp(-sigma * (si.t * glm::length(pr.ray.d)));
        } else {
          for (int c = 0; c < 3; ++c) pr.weight[c] = sigma[c] > 0.0f ? 0.0f : pr.weight[c];
        }
      }
    }
    if (!hit) {
      radiance += pr.weight * escaped_radiance(pr);
      continue;
    }
    const Material& m = m_scene.materials[si.material];
    const ShadingPoint sp =
        make_shading_point(si, -glm::normalize(pr.ray.d), m, m_scene.textures, m_options.terminator_fix);
    shade(pr, sp, m, sampler, radiance, counts, stack);
  }
  counts.truncated_weight += m_truncated;
  m_primary = nullptr;
  return radiance;
}

template <class Tap>
Rgb BasicWhittedIntegrator<Tap>::escaped_radiance(const PendingRay& pr) const {
  const int32_t env = m_scene.environment_light();
  if (env < 0) return m_scene.render.background;
  const Vec3 d = glm::normalize(pr.ray.d);
  const Rgb l = environment_radiance(std::get<EnvironmentLight>(m_scene.render_lights()[size_t(env)]), d);
  return l * light_mis_weight(pr, env, nullptr);
}

template <class Tap>
void BasicWhittedIntegrator<Tap>::shade(const PendingRay& pr, const ShadingPoint& sp, const Material& m, Sampler& sampler,
                              Rgb& radiance, RayCounts& counts, std::vector<PendingRay>& stack) const {
  const bool passes_light = transmissive(m);
  if (!sp.front && !passes_light && m.back_face == BackFace::Cull) {
    // an invisible back face (the accel filters them out; this covers any shape it does not)
    push(stack, continuation(pr, sp, pr.media, m_options.offset));
    return;
  }
  if (sp.front || m.back_face == BackFace::Shade) {
    Rgb emission = emitted_radiance(m.emission, m.emission_texture, m_scene.textures, sp.si.uv_of(m.emission_uv));
    if (m.emits()) {
      // a clear coat lies above the emission (KHR_materials_clearcoat)
      emission *= light_mis_weight(pr, m_scene.light_of_object(sp.si.object), &sp.si) * clearcoat_transmittance(m, sp, m_scene.textures);
    }

    radiance += pr.weight * (emission + m.ambient);
  }
  if (!sp.front && !passes_light && m.back_face == BackFace::Black) {
    record_primary(pr, sp, Rgb(0.0f));  // a black back face is seen, black
    return;
  }

  // a dielectric boundary: the media on either side decide the relative index
  float eta = 1.0f;
  MediumStack beyond = pr.media;
  if (is_medium_boundary(m)) {
    const MediumCrossing c = cross_boundary(m_scene.materials, pr.media, sp.si.material, sp.front);
    if (!c.real) {
      // a crossing that changes no medium: the ray goes on unbent, using no bounce
      push(stack, continuation(pr, sp, c.after, m_options.offset));
      return;
    }
    eta = c.eta_t / c.eta_i;
    beyond = c.after;
  }
  const Bsdf bsdf = make_bsdf(m, sp, m_scene.textures, eta);
  if (m_primary) record_primary(pr, sp, albedo_of(bsdf));
  const uint8_t lobes_here = lobes(bsdf);
  const bool can_bounce = pr.depth < m_options.max_depth;
  const float lobe_count = (lobes_here & lobe::glossy) && can_bounce ? float(lobe_samples(pr)) : 0.0f;
  if (lobes_here & (lobe::diffuse | lobe::glossy)) radiance += pr.weight * direct_light(sp, bsdf, lobe_count, sampler, counts);
  if (!can_bounce) {
    const DeltaLobes d = delta_lobes(bsdf, sp.to_local(sp.wo));
    for (int i = 0; i < d.count; ++i) {
      m_truncated += image_share(pr.weight * d.lobes[i].weight, d.lobes[i].lobe & lobe::transmission ? beyond : pr.media);
    }
    return;
  }
  if (lobes_here & lobe::delta) scatter_delta(pr, sp, bsdf, beyond, eta, stack);
  if (lobes_here & lobe::glossy) scatter_glossy(pr, sp, bsdf, beyond, sampler, stack);
}

template <class Tap>
void BasicWhittedIntegrator<Tap>::scatter_delta(const PendingRay& pr, const ShadingPoint& sp, const Bsdf& bsdf, const MediumStack& beyond,
                                      float eta, std::vector<PendingRay>& stack) const {
  const DeltaLobes d = delta_lobes(bsdf, sp.to_local(sp.wo));
  int first = 0, end = d.count;
  float scale = 1.0f;
  if (d.count == 2 && (d.lobes[0].lobe & lobe::transmission) != (d.lobes[1].lobe & lobe::transmission) &&
      pr.depth >= m_options.split_depth) {
    // past the split depth a dielectric continues along its reflection or its refraction, chosen
    // with probability p_i proportional to the share of the image its weight carries (radiance
    // over n^2 in the medium it enters: R and 1 - R for clear glass) and weighted 1 / p_i: the
    // same expected radiance from one ray instead of two (a hash of the path, not a sampler
    // dimension, draws the choice, so it does not depend on the order the paths are traced in)
    auto share = [&](int i) {
      return float(image_share(pr.weight * d.lobes[i].weight, d.lobes[i].lobe & lobe::transmission ? beyond : pr.media));
    };
    const float w0 = share(0), w1 = share(1);
    if (!(w0 + w1 > 0.0f)) return;
    const float p0 = w0 / (w0 + w1);
    first = unit_float(hash_u32(pr.key)) < p0 ? 0 : 1;
    end = first + 1;
    scale = 1.0f / (first == 0 ? p0 : 1.0f - p0);
  }
  for (int i = first; i < end; ++i) {
    const BsdfSample& l = d.lobes[i];
    const bool transmitted = l.lobe & lobe::transmission;
    Vec3 wi = glm::normalize(sp.to_world(l.wi));
    // a direction found with the shading normal must still leave on its side of the surface:
    // fall back to the geometric normal's mirror or refracted direction
    if (!transmitted && glm::dot(wi, sp.ng) <= 0.0f) wi = reflect(sp.wo, sp.ng);
    if (transmitted && glm::dot(wi, sp.ng) >= 0.0f) {
      Vec3 wg(0.0f);
      float cos_t = 0.0f;
      wi = refract(sp.wo, sp.ng, 1.0f / eta, wg, cos_t) ? glm::normalize(wg) : -sp.ng;
    }
    push(stack, child(pr, transmitted ? RayType::Refraction : RayType::Reflection, spawn_ray(sp.si, wi, m_options.offset),
                      pr.weight * l.weight * scale, transmitted ? beyond : pr.media, uint32_t(i)));
  }
}

template <class Tap>
void BasicWhittedIntegrator<Tap>::scatter_glossy(const PendingRay& pr, const ShadingPoint& sp, const Bsdf& bsdf, const MediumStack& beyond,
                                       Sampler& sampler, std::vector<PendingRay>& stack) const {
  const int k = lobe_samples(pr);
  const uint32_t dim = sampler.next_dimension(), dim_choice = sampler.next_dimension();
  const Vec3 wo_l = sp.to_local(sp.wo);
  for (int j = 0; j < k; ++j) {
    const BsdfSample s = sample(bsdf, wo_l, sampler.get_1d_at(dim_choice, uint32_t(j), uint32_t(k)),
                                sampler.get_2d_at(dim, uint32_t(j), uint32_t(k)), lobe::glossy | lobe::reflection | lobe::transmission);
    if (!s) continue;
    const bool transmitted = s.lobe & lobe::transmission;
    const Vec3 wi = glm::normalize(sp.to_world(s.wi));
    if (transmitted ? glm::dot(wi, sp.ng) >= 0.0f : glm::dot(wi, sp.ng) <= 0.0f) continue;
    PendingRay r = child(pr, transmitted ? RayType::Refraction : RayType::Reflection, spawn_ray(sp.si, wi, m_options.offset),
                         pr.weight * s.weight / float(k), transmitted ? beyond : pr.media, 16U + uint32_t(j));
    // light sampling covers only directions above the surface: a transmitted lobe ray counts
    // what it hits in full
    r.lobe_pdf = transmitted ? 0.0f : s.pdf;
    r.lobe_count = float(k);
    r.lobe_origin = sp.si.p;
    r.glossy_split = true;
    push(stack, std::move(r));
  }
}

template class BasicWhittedIntegrator<NoRayTap>;
template class BasicWhittedIntegrator<RecordingRayTap>;

}  // namespace lancer
