// Recursive Whitted ray tracing (shadow, reflection and refraction rays), run iteratively.
#pragma once

#include "lancer/core/color.h"
#include "lancer/core/ray.h"
#include "lancer/render/medium_stack.h"
#include "lancer/render/ray_counts.h"
#include "lancer/render/ray_offset.h"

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

class WhittedIntegrator {
 public:
  WhittedIntegrator(const Scene& scene, const IntegratorOptions& options);

  /// Radiance along a camera ray. `stack` is scratch space reused across calls (no recursion:
  /// any max_depth is safe for the thread's stack).
  Rgb li(const Ray& ray, RayCounts& counts, std::vector<PendingRay>& stack) const;

 private:
  Rgb direct_light(const SurfaceInteraction& si, const Material& m, const Vec3& wo, RayCounts& counts) const;
  void scatter_dielectric(const PendingRay& in, const SurfaceInteraction& si, const Vec3& wo,
                          std::vector<PendingRay>& stack) const;
  void push(std::vector<PendingRay>& stack, const PendingRay& parent, RayType type, const Ray& ray,
            const Rgb& weight, const MediumStack& media) const;

  const Scene& m_scene;
  IntegratorOptions m_options;
};

}  // namespace lancer
