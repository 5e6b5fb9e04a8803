// Recursive Whitted ray tracing (shadow, reflection and refraction rays), run iteratively, with
// the distributed extensions: area lights, glossy lobes sampled and combined with light sampling
// by multiple importance sampling. Transport only: materials and lights keep their own
// evaluation, sampling and densities (bsdf/, light/).
#pragma once

#include "lancer/accel/embree_accel.h"
#include "lancer/accel/ray_recorder.h"
#include "lancer/bsdf/bsdf.h"
#include "lancer/core/color.h"
#include "lancer/core/ray.h"
#include "lancer/render/aov.h"
#include "lancer/render/ray_counts.h"
#include "lancer/render/ray_offset.h"
#include "lancer/render/sampler.h"
#include "lancer/scene/medium_stack.h"
#include "lancer/scene/render_settings.h"

#include <cstdint>
#include <vector>

namespace lancer {

class Scene;
struct Material;
struct ShadingPoint;
struct LightSample;

struct IntegratorOptions {
  int max_depth = 8;          // specular and glossy bounces; primary ray = depth 0
  int split_depth = split_at_every_depth;  // dielectric hits at a depth below it trace both delta lobes, deeper ones one by weight
  float min_weight = 1e-4f;   // rays whose path weight falls below this are not traced
  OffsetPolicy offset;
  int light_samples = 1;      // shadow rays per area light per shading point, stratified over the light
  LightSampling light_sampling = LightSampling::Auto;
  int max_separate_emitters = 8;  // with more area lights, light_samples in total, lights chosen by power
  int glossy_samples = 4;     // lobe rays at the first glossy hit of a path (1 at later ones)
  bool glossy_mis = true;     // false: glossy lobes see area lights through lobe sampling only
  bool terminator_fix = true; // shadow rays from smooth-normal meshes leave from Hanika's lifted point
};

enum class RayType : uint8_t { Camera, Reflection, Refraction };

/// A ray still to trace with the weight its radiance carries to the pixel.
struct PendingRay {
  Ray ray;
  Rgb weight{1.0f};
  int depth = 0;
  RayType type = RayType::Camera;
  MediumStack media;
  // a ray sampled from a glossy lobe: the lobe's density of its direction and how many lobe
  // samples were taken with it, for the MIS weight of the light it may hit (0 = not a lobe ray)
  float lobe_pdf = 0.0f;
  float lobe_count = 0.0f;
  Vec3 lobe_origin{0.0f};      // the shading point it left
  bool glossy_split = false;   // a glossy hit upstream already split the path
  uint32_t key = 0;            // the camera sample and the branches taken: draws the choice of a lobe past split_depth
};

/// What the integrator does with each ray it traces: nothing when rendering, or append it to a
/// RayRecorder (`lancer bench --trace-only` replays them). A template parameter of the integrator,
/// so a render pays nothing for the bench's instrumentation.
struct NoRayTap {
  void intersect(const Ray&) const {}
  void occluded(const Ray&) const {}
};
struct RecordingRayTap {
  RayRecorder* recorder = nullptr;
  void intersect(const Ray& ray) const { recorder->rays.push_back({ray, false, false}); }
  void occluded(const Ray& ray) const { recorder->rays.push_back({ray, true, false}); }
};

template <class Tap>
class BasicWhittedIntegrator {
 public:
  BasicWhittedIntegrator(const Scene& scene, const IntegratorOptions& options, Tap tap = {});

  /// Radiance along a camera ray. `stack` is scratch space reused across calls (no recursion:
  /// any max_depth is safe for the thread's stack). With `primary`, also the ray's first
  /// visible hit (for the AOVs); it does not change the radiance.
  Rgb li(const Ray& ray, Sampler& sampler, RayCounts& counts, std::vector<PendingRay>& stack,
         PrimaryHit* primary = nullptr) const;
  /// The same, with the camera ray's closest hit already found (a packet query): first_hit is
  /// null for a miss.
  Rgb li_from_hit(const Ray& ray, const RawHit* first_hit, Sampler& sampler, RayCounts& counts,
                  std::vector<PendingRay>& stack, PrimaryHit* primary = nullptr) const;

 private:
  Rgb trace(const Ray& ray, const RawHit* first_hit, bool first_known, Sampler& sampler, RayCounts& counts,
            std::vector<PendingRay>& stack, PrimaryHit* primary) const;
  /// Keeps the camera ray's first visible hit in m_primary (once per li() call).
  void record_primary(const PendingRay& pr, const ShadingPoint& sp, const Rgb& albedo) const;
  void shade(const PendingRay& pr, const ShadingPoint& sp, const Material& m, Sampler& sampler, Rgb& radiance,
             RayCounts& counts, std::vector<PendingRay>& stack) const;
  void scatter_delta(const PendingRay& pr, const ShadingPoint& sp, const Bsdf& bsdf, const MediumStack& beyond, float eta,
                     std::vector<PendingRay>& stack) const;
  void scatter_glossy(const PendingRay& pr, const ShadingPoint& sp, const Bsdf& bsdf, const MediumStack& beyond,
                      Sampler& sampler, std::vector<PendingRay>& stack) const;
  // direct light (direct_light.cpp)
  Rgb direct_light(const ShadingPoint& sp, const Bsdf& bsdf, float lobe_count, Sampler& sampler, RayCounts& counts) const;
  Rgb light_contribution(const ShadingPoint& sp, const Bsdf& bsdf, const LightSample& ls, float pick_pdf, float lobe_count,
                         RayCounts& counts) const;
  /// light_contribution's shadow query and its value if the query is not blocked; false (value
  /// zero, no query) when the sample brings nothing.
  bool shadow_query(const ShadingPoint& sp, const Bsdf& bsdf, const LightSample& ls, float pick_pdf, float lobe_count,
                    Ray& shadow, Rgb& value) const;
  /// The MIS weight of light `index` found by lobe ray pr (at hit si, or escaping when null).
  float light_mis_weight(const PendingRay& pr, int32_t index, const SurfaceInteraction* si) const;
  /// Background or environment radiance along an escaping ray (with its MIS weight).
  Rgb escaped_radiance(const PendingRay& pr) const;

  int lobe_samples(const PendingRay& pr) const;
  /// The part of the pixel a cut path of this weight would have brought (for the truncation report).
  double image_share(const Rgb& weight, const MediumStack& media) const;
  void push(std::vector<PendingRay>& stack, PendingRay ray) const;

  // the wavefront integrator runs the same leaf steps (escapes, MIS weights, shadow queries,
  // delta scattering, the truncation report) over batches of rays
  friend class WavefrontIntegrator;

  const Scene& m_scene;
  IntegratorOptions m_options;
  Tap m_tap;
  // weight of rays cut in the current li() call; one integrator per thread (see renderer)
  mutable double m_truncated = 0.0;
  mutable PrimaryHit* m_primary = nullptr;  // the current li() call's, or null
};

using WhittedIntegrator = BasicWhittedIntegrator<NoRayTap>;
using RecordingWhittedIntegrator = BasicWhittedIntegrator<RecordingRayTap>;

}  // namespace lancer
