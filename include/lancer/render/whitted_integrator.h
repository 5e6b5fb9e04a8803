// Recursive Whitted ray tracing (shadow, reflection and refraction rays), run iteratively, with
// the distributed extensions: area lights, glossy lobes sampled and combined with light sampling
// by multiple importance sampling.
#pragma once

#include "lancer/accel/embree_accel.h"
#include "lancer/core/color.h"
#include "lancer/core/ray.h"
#include "lancer/scene/medium_stack.h"
#include "lancer/render/ray_counts.h"
#include "lancer/render/ray_offset.h"
#include "lancer/render/sampler.h"
#include "lancer/scene/emitter.h"

#include <cstdint>
#include <vector>

namespace lancer {

class Scene;
struct Material;
struct SurfaceInteraction;

struct IntegratorOptions {
  int max_depth = 8;          // specular bounces; primary ray = depth 0
  float min_weight = 1e-4f;   // rays whose path weight falls below this are not traced
  OffsetPolicy offset;
  int light_samples = 1;      // shadow rays per area light per shading point, stratified over the light
  LightSampling light_sampling = LightSampling::SolidAngle;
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
  float mis_density = 0.0f;  // lobe-sampled ray: samples x pdf of its direction (0 = none)
  Vec3 mis_origin{0.0f};     // the shading point it left, for the light pdf of what it hits
  bool glossy_split = false; // a glossy hit upstream already split the path
};

/// How a smooth interface splits light (Fresnel R to reflection, the rest to transmission).
struct InterfaceWeights {
  float specular = 1.0f;       // scales the dielectric Fresnel reflectance
  Rgb extra_reflection{0.0f};  // added to the reflection weight (metal part of a glTF material)
  Rgb transmission{1.0f};      // tint of the transmitted part
  bool thin = false;           // thin-walled: no bending, no medium change
};

/// One direction's worth of a BRDF for direct light: the part only light sampling covers, and
/// the glossy part that lobe sampling covers too (weighted by MIS), with the lobe's pdf.
struct DirectTerms {
  Rgb plain{0.0f};
  Rgb glossy{0.0f};
  float lobe_pdf = 0.0f;
};

class WhittedIntegrator {
 public:
  WhittedIntegrator(const Scene& scene, const IntegratorOptions& options);

  /// Radiance along a camera ray. `stack` is scratch space reused across calls (no recursion:
  /// any max_depth is safe for the thread's stack).
  Rgb li(const Ray& ray, Sampler& sampler, RayCounts& counts, std::vector<PendingRay>& stack) const;
  /// The same, with the camera ray's closest hit already found (a packet query): first_hit is
  /// null for a miss.
  Rgb li_from_hit(const Ray& ray, const RawHit* first_hit, Sampler& sampler, RayCounts& counts,
                  std::vector<PendingRay>& stack) const;

 private:
  Rgb li_from_hit(const Ray& ray, const RawHit* first_hit, Sampler& sampler, RayCounts& counts, std::vector<PendingRay>& stack,
                  bool first_known) const;
  void shade(const PendingRay& pr, SurfaceInteraction& si, const Material& m, const Vec3& wo, Sampler& sampler,
             Rgb& radiance, RayCounts& counts, std::vector<PendingRay>& stack) const;
  template <typename Terms>
  Rgb direct_light(const SurfaceInteraction& si, float lobe_count, Sampler& sampler, RayCounts& counts,
                   const Terms& terms) const;
  template <typename Terms>
  Rgb emitter_light(const SurfaceInteraction& si, const Emitter& e, float pick_pdf, float u_pick, uint32_t dim, uint32_t j,
                    uint32_t n, float lobe_count, Sampler& sampler, RayCounts& counts, const Terms& terms) const;
  void scatter_interface(const PendingRay& in, const SurfaceInteraction& si, const Vec3& wo, const InterfaceWeights& w,
                         std::vector<PendingRay>& stack) const;
  void scatter_rough_interface(const PendingRay& in, const SurfaceInteraction& si, const Vec3& wo, const InterfaceWeights& w,
                               float alpha, Sampler& sampler, std::vector<PendingRay>& stack) const;
  template <typename Fresnel>
  void scatter_glossy_reflection(const PendingRay& in, const SurfaceInteraction& si, const Vec3& wo, float alpha,
                                 const Fresnel& fresnel, Sampler& sampler, std::vector<PendingRay>& stack) const;
  float emission_mis_weight(const PendingRay& pr, const SurfaceInteraction& si) const;
  int lobe_samples(const PendingRay& pr) const;
  void push(std::vector<PendingRay>& stack, const PendingRay& parent, RayType type, const Ray& ray,
            const Rgb& weight, const MediumStack& media, int depth_step = 1) const;
  void push_lobe(std::vector<PendingRay>& stack, const PendingRay& parent, RayType type, const Ray& ray, const Rgb& weight,
                 const MediumStack& media, float mis_density, const Vec3& origin) const;

  const Scene& m_scene;
  IntegratorOptions m_options;
  // weight of rays cut in the current li() call; one integrator per thread (see renderer)
  mutable double m_truncated = 0.0;
};

}  // namespace lancer
