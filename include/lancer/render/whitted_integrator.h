// Recursive Whitted ray tracing (shadow, reflection and refraction rays), run iteratively.
#pragma once

#include "lancer/core/color.h"
#include "lancer/core/ray.h"
#include "lancer/render/medium_stack.h"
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
};

enum class RayType : uint8_t { Camera, Reflection, Refraction };

/// A ray still to trace with the weight its radiance carries to the pixel.
struct PendingRay {
  Ray ray;
  Rgb weight{1.0f};
  int depth = 0;
  RayType type = RayType::Camera;
  MediumStack media;
};

/// How a smooth interface splits light (Fresnel R to reflection, the rest to transmission).
struct InterfaceWeights {
  float specular = 1.0f;       // scales the dielectric Fresnel reflectance
  Rgb extra_reflection{0.0f};  // added to the reflection weight (metal part of a glTF material)
  Rgb transmission{1.0f};      // tint of the transmitted part
  bool thin = false;           // thin-walled: no bending, no medium change
};

class WhittedIntegrator {
 public:
  WhittedIntegrator(const Scene& scene, const IntegratorOptions& options);

  /// Radiance along a camera ray. `stack` is scratch space reused across calls (no recursion:
  /// any max_depth is safe for the thread's stack).
  Rgb li(const Ray& ray, Sampler& sampler, RayCounts& counts, std::vector<PendingRay>& stack) const;

 private:
  void shade(const PendingRay& pr, SurfaceInteraction& si, const Material& m, const Vec3& wo, Sampler& sampler,
             Rgb& radiance, RayCounts& counts, std::vector<PendingRay>& stack) const;
  template <typename BrdfCos>
  Rgb direct_light(const SurfaceInteraction& si, Sampler& sampler, RayCounts& counts, const BrdfCos& brdf_cos) const;
  template <typename BrdfCos>
  Rgb emitter_light(const SurfaceInteraction& si, const Emitter& e, float pick_pdf, float u_pick_base, uint32_t dim,
                    uint32_t j, uint32_t n, Sampler& sampler, RayCounts& counts, const BrdfCos& brdf_cos) const;
  void scatter_interface(const PendingRay& in, const SurfaceInteraction& si, const Vec3& wo, const InterfaceWeights& w,
                         std::vector<PendingRay>& stack) const;
  void push(std::vector<PendingRay>& stack, const PendingRay& parent, RayType type, const Ray& ray,
            const Rgb& weight, const MediumStack& media, int depth_step = 1) const;

  const Scene& m_scene;
  IntegratorOptions m_options;
};

}  // namespace lancer
