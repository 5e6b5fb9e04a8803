// The wavefront (stream) form of the Whitted integrator: a batch of camera samples goes through
// the integrator's steps one stage at a time (all rays of a depth traced in 16-ray packets, their
// hits shaded, every shadow ray of the batch traced in packets at the end), with the recursive
// integrator's leaf functions (shading point, BSDF, light sampling, delta scattering). Each path
// vertex draws the sampler dimensions the recursive integrator's depth-first order gives it, and
// each path sums its terms in that order, so the radiance is the recursive one's.
#pragma once

#include "lancer/render/aov.h"
#include "lancer/render/ray_counts.h"
#include "lancer/render/ray_queue.h"
#include "lancer/render/sampler.h"
#include "lancer/render/shading_point.h"
#include "lancer/render/whitted_integrator.h"

#include <string>
#include <vector>

namespace lancer {

class Scene;

/// One camera sample of a batch: its ray and the (pixel, sample index) its sampler starts from.
struct CameraSample {
  Ray ray;
  int px = 0, py = 0, sample = 0;
};

/// Why scene cannot be rendered by the wavefront integrator (then the recursive one renders it);
/// empty when it can. recording: the render keeps its rays for `bench --trace-only`.
std::string wavefront_unsupported(const Scene& scene, bool recording);

class WavefrontIntegrator {
 public:
  WavefrontIntegrator(const Scene& scene, const IntegratorOptions& options);

  /// Radiance of each of n camera samples into radiance[i] (and their first visible hits into
  /// primary[i] when given). A path that meets what the wavefront does not handle yet (a glossy
  /// lobe that scatters) is rendered by the recursive integrator instead, counted in
  /// counts.recursive_paths.
  void render(const CameraSample* samples, int n, Sampler& sampler, RayCounts& counts, Rgb* radiance, PrimaryHit* primary);

 private:
  /// One traced ray of a path's tree. Children are linked in the order the recursive integrator
  /// pushes them on its stack.
  struct Node {
    int32_t first_child = -1, last_child = -1, next_sibling = -1;
    int32_t direct = -1;  // its direct-light record, or -1
    Rgb emitted{0.0f};    // weight x (emission + ambient), or x the escaped radiance
    Rgb direct_term{0.0f};
  };
  struct Path {
    int32_t root = -1;
    bool fallback = false;  // rendered by the recursive integrator
    bool first_hit = false;
    RawHit hit;             // the camera ray's closest hit (for the fallback)
  };
  struct Queued {
    PendingRay pr;
    int32_t path, node;
  };
  /// A shading point's direct light: its light samples are slots [first_slot, ...) once drawn.
  struct Direct {
    Rgb weight;
    int32_t path, node;
    int32_t deferred = -1;   // its Deferred entry while its dimension is not known yet, else -1
    uint32_t dimension = 0;  // the sampler dimension its draws start at
    uint32_t first_slot = 0;
  };
  /// What drawing the light samples needs, kept until the path's tree is traced.
  struct Deferred {
    ShadingPoint sp;
    Bsdf bsdf;
    float lobe_count;
  };

  int32_t add_node(int32_t parent);
  void shade(const Queued& q, const SurfaceInteraction& si, const CameraSample& c, Sampler& sampler, PrimaryHit* primary,
             std::vector<Queued>& next);
  void push_rays(const Queued& q, std::vector<Queued>& next);
  void assign_dimensions(const Path& path);
  /// Draws the light samples of shading point sp (the sampler at its dimension); the first slot.
  uint32_t queue_light_samples(const ShadingPoint& sp, const Bsdf& bsdf, float lobe_count, Sampler& sampler);
  Rgb sum_light_samples(const Direct& d) const;
  Rgb path_radiance(const Path& path) const;

  const Scene& m_scene;
  IntegratorOptions m_options;
  WhittedIntegrator m_recursive;  // leaf steps, and the fallback for unsupported paths
  uint32_t m_direct_dimensions = 0;  // sampler dimensions one direct-light estimate draws
  // per-batch scratch, reused
  std::vector<Path> m_paths;
  std::vector<Node> m_nodes;
  std::vector<Direct> m_directs;
  std::vector<Deferred> m_deferred;
  std::vector<Queued> m_current, m_next, m_children;
  std::vector<PendingRay> m_spawned;
  std::vector<Rgb> m_slots;  // every light sample's unblocked value, in direct_light's order
  std::vector<int32_t> m_stack;
  HitQueue m_hits;
  ShadowQueue m_shadow;
  std::vector<PendingRay> m_fallback_stack;
};

}  // namespace lancer
