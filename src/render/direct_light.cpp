// Direct light at a shading point: every area light sampled light_samples times (stratified
// over the light), or light_samples lights chosen by power when there are many; each delta
// light once; the glossy part weighted against lobe sampling by the power heuristic, with the
// same BSDF evaluation in the same frame for both strategies.
#include "lancer/render/whitted_integrator.h"

#include "lancer/light/light.h"
#include "lancer/render/shading_point.h"
#include "lancer/scene/scene.h"

#include <algorithm>
#include <cmath>

namespace lancer {
namespace {

/// a^2 / (a^2 + b^2) for the sample counts x densities a (this strategy) and b (the other),
/// computed by their ratio so that large densities (a near-delta GGX lobe) do not overflow.
float power_heuristic(float a, float b) {
  if (!(a > 0.0f)) return 0.0f;
  if (!(b > 0.0f)) return 1.0f;
  if (std::isinf(a) || std::isinf(b)) return std::isinf(a) ? (std::isinf(b) ? 0.5f : 1.0f) : 0.0f;
  if (a >= b) {
    const float r = b / a;
    return 1.0f / (1.0f + r * r);
  }
  const float r = a / b;
  return r * r / (1.0f + r * r);
}

constexpr uint8_t diffuse_lobes = lobe::diffuse | lobe::reflection | lobe::transmission;
constexpr uint8_t glossy_lobes = lobe::glossy | lobe::reflection | lobe::transmission;

/// A shadow ray towards a point (or a direction when at_infinity). From a lifted point the ray
/// leaves on the front side of the facet whatever the light's direction: the lift puts the
/// origin on the smooth surface the shading normals describe, above the facet and its
/// neighbours, which is what removes the terminator's steps.
Ray shadow_ray(const ShadingPoint& sp, const Vec3& target, bool at_infinity, const OffsetPolicy& policy) {
  if (!sp.lifted()) return at_infinity ? spawn_ray(sp.si, target, policy) : spawn_ray_to(sp.si, target, policy);
  SurfaceInteraction from = sp.si;
  from.p = sp.p_shadow;
  Ray r;
  r.o = offset_ray_origin(from, sp.ng, policy);
  r.time = sp.si.time;
  if (at_infinity) {
    r.d = target;
  } else {
    r.d = target - r.o;
    r.tmax = policy.fixed_epsilon > 0.0f ? 1.0f - policy.fixed_epsilon / glm::length(r.d) : 1.0f - gamma_bound(8);
  }
  return r;
}

}  // namespace

template <class Tap>
bool BasicWhittedIntegrator<Tap>::shadow_query(const ShadingPoint& sp, const Bsdf& bsdf, const LightSample& ls, float pick_pdf,
                                               float lobe_count, Ray& shadow, Rgb& value) const {
  value = Rgb(0.0f);
  // shadow rays leave above the surface, or from the lifted point of a smooth mesh's front
  const bool above = glm::dot(sp.ng, ls.wi) > 0.0f;
  if (!above && !sp.lifted()) return false;
  const Vec3 wo_l = sp.to_local(sp.wo), wi_l = sp.to_local(ls.wi);
  const Rgb plain = eval(bsdf, wo_l, wi_l, diffuse_lobes);
  // the glossy part is shared with lobe sampling, which only reaches directions above the surface
  Rgb glossy = above ? eval(bsdf, wo_l, wi_l, glossy_lobes) : Rgb(0.0f);
  if (!ls.delta && lobe_count > 0.0f && max_component(glossy) > 0.0f) {
    glossy *= m_options.glossy_mis ? power_heuristic(float(m_options.light_samples) * ls.pdf * pick_pdf,
                                                     lobe_count * pdf(bsdf, wo_l, wi_l, glossy_lobes))
                                   : 0.0f;
  }
  const Rgb f = plain + glossy;
  if (max_component(f) <= 0.0f) return false;
  if (ls.infinite) {
    shadow = shadow_ray(sp, ls.wi, true, m_options.offset);
  } else if (ls.delta) {
    shadow = shadow_ray(sp, ls.p, false, m_options.offset);
  } else {
    // the shadow ray joins two offset points: off the shading point and off the light sample
    SurfaceInteraction light_point;
    light_point.p = ls.p;
    light_point.p_error = ls.p_error;
    light_point.ng = ls.n;
    shadow = shadow_ray(sp, offset_ray_origin(light_point, sp.si.p - ls.p, m_options.offset), false, m_options.offset);
  }
  value = f * ls.radiance / (ls.pdf * pick_pdf);
  return true;
}

template <class Tap>
Rgb BasicWhittedIntegrator<Tap>::light_contribution(const ShadingPoint& sp, const Bsdf& bsdf, const LightSample& ls, float pick_pdf,
                                          float lobe_count, RayCounts& counts) const {
  Ray shadow;
  Rgb value;
  if (!shadow_query(sp, bsdf, ls, pick_pdf, lobe_count, shadow, value)) return Rgb(0.0f);
  ++counts.shadow;
  m_tap.occluded(shadow);
  if (m_scene.occluded(shadow)) return Rgb(0.0f);
  return value;
}

template <class Tap>
Rgb BasicWhittedIntegrator<Tap>::direct_light(const ShadingPoint& sp, const Bsdf& bsdf, float lobe_count, Sampler& sampler,
                                    RayCounts& counts) const {
  Rgb sum(0.0f);
  const std::vector<RenderLight>& lights = m_scene.render_lights();
  const std::vector<uint32_t>& area = m_scene.area_lights();
  const Vec3& x = sp.si.p;
  const LightSampling strategy = m_options.light_sampling;
  if (!area.empty() && m_options.light_samples > 0) {
    const uint32_t n = uint32_t(m_options.light_samples);
    const uint32_t dim = sampler.next_dimension(), dim_pick = sampler.next_dimension();
    if (area.size() <= size_t(m_options.max_separate_emitters)) {
      // every light gets n samples, stratified over it (a separate pattern per light)
      for (size_t k = 0; k < area.size(); ++k) {
        const RenderLight& light = lights[area[k]];
        const uint32_t dk = k == 0 ? dim : sampler.next_dimension();
        const bool mesh = std::holds_alternative<TriangleMeshLight>(light);
        Rgb acc(0.0f);
        for (uint32_t j = 0; j < n; ++j) {
          // the pick dimension chooses a triangle of a mesh light; other shapes do not draw it
          const float u_pick = mesh ? sampler.get_1d_at(dim_pick, j, n) : 0.5f;
          const LightSample ls = sample_light(light, m_scene.textures, x, sampler.get_2d_at(dk, j, n), u_pick, strategy);
          if (ls) acc += light_contribution(sp, bsdf, ls, 1.0f, lobe_count, counts);
        }
        sum += acc / float(n);
      }
    } else {
      // n samples in total; each picks a light by power
      const std::vector<float>& cdf = m_scene.area_light_power_cdf();
      Rgb acc(0.0f);
      for (uint32_t j = 0; j < n; ++j) {
        const float u = sampler.get_1d_at(dim_pick, j, n);
        const size_t k = std::min(size_t(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin()), area.size() - 1);
        const float lo = k ? cdf[k - 1] : 0.0f, pick = cdf[k] - lo;
        // reuse u within the chosen light's CDF interval for the triangle choice
        const float u_within = std::clamp((u - lo) / pick, 0.0f, 0x1.fffffep-1f);
        const LightSample ls = sample_light(lights[area[k]], m_scene.textures, x, sampler.get_2d_at(dim, j, n), u_within, strategy);
        if (ls) acc += light_contribution(sp, bsdf, ls, pick, lobe_count, counts);
      }
      sum += acc / float(n);
    }
  }
  // delta lights come first in render_lights(); lobe sampling never finds them
  const size_t delta_count = area.empty() ? lights.size() : area.front();
  for (size_t i = 0; i < delta_count; ++i) {
    const LightSample ls = sample_light(lights[i], m_scene.textures, x, Vec2(0.5f), 0.5f, strategy);
    if (ls && max_component(ls.radiance) > 0.0f) sum += light_contribution(sp, bsdf, ls, 1.0f, 0.0f, counts);
  }
  return sum;
}

template <class Tap>
float BasicWhittedIntegrator<Tap>::light_mis_weight(const PendingRay& pr, int32_t index, const SurfaceInteraction* si) const {
  if (pr.lobe_pdf <= 0.0f || !m_options.glossy_mis || m_options.light_samples <= 0 || index < 0) return 1.0f;
  const std::vector<uint32_t>& area = m_scene.area_lights();
  float pick = 1.0f;
  if (area.size() > size_t(m_options.max_separate_emitters)) {
    const std::vector<float>& cdf = m_scene.area_light_power_cdf();
    const size_t a = size_t(index) - area.front();
    pick = cdf[a] - (a ? cdf[a - 1] : 0.0f);
  }
  const RenderLight& light = m_scene.render_lights()[size_t(index)];
  const float pdf_light = si ? light_pdf(light, pr.lobe_origin, LightHit{si->p, si->ng, si->primitive}, m_options.light_sampling)
                             : light_pdf_direction(light, pr.lobe_origin, glm::normalize(pr.ray.d), m_options.light_sampling);
  return power_heuristic(pr.lobe_count * pr.lobe_pdf, float(m_options.light_samples) * pick * pdf_light);
}

template class BasicWhittedIntegrator<NoRayTap>;
template class BasicWhittedIntegrator<RecordingRayTap>;

}  // namespace lancer
