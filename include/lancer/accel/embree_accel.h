// The BVH seam: Embree behind an opaque pointer, with build, closest-hit and any-hit queries.
#pragma once

#include "lancer/core/math.h"
#include "lancer/core/ray.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace lancer {

/// Decides whether a hit on a triangle counts (alpha masks, culled back faces), for closest-hit
/// and shadow rays alike. dir is the ray's direction in the mesh's space; ray_hash identifies
/// the ray, for stochastic coverage.
struct HitFilter {
  bool (*accept)(const void* user, uint32_t primitive, float u, float v, const Vec3& dir, uint32_t ray_hash) = nullptr;
  const void* user = nullptr;
};

/// Triangle data shared with Embree; positions must have one readable element past the end.
struct AccelMesh {
  const Vec3* positions = nullptr;
  size_t vertex_count = 0;
  const uint32_t* indices = nullptr;
  size_t triangle_count = 0;
  const HitFilter* filter = nullptr;  // must outlive the accel; nullptr = every hit counts
  std::vector<const Vec3*> motion_steps;  // vertex motion: positions per time step (padded like positions)
};

/// One time step of a moving instance: T(translation) R(rotation) S(scale); Embree
/// interpolates scale and translation linearly and the rotation by slerp.
struct InstanceStep {
  Vec3 scale{1.0f};
  Vec4 rotation{0.0f, 0.0f, 0.0f, 1.0f};  // quaternion x, y, z, w
  Vec3 translation{0.0f};
};

/// An analytic sphere; its address must stay valid for the accel's lifetime.
struct AccelSphere {
  Vec3 center{0.0f};
  float radius = 1.0f;
};

/// An analytic disk (centre, unit normal, radius); its address must stay valid.
struct AccelDisk {
  Vec3 center{0.0f};
  Vec3 normal{0.0f, 0.0f, 1.0f};
  float radius = 1.0f;
};

/// Closest hit: `object` is the top-level id passed to add_*; u, v are Embree's barycentrics.
struct RawHit {
  float t = 0.0f;
  float u = 0.0f;
  float v = 0.0f;
  uint32_t object = 0;
  uint32_t primitive = 0;
};

struct AccelOptions {
  enum class Quality { Low, Medium, High };
  Quality quality = Quality::Medium;
  bool robust = false;  // Embree's watertight-at-a-cost traversal
  bool compact = false;
  int threads = 0;      // BVH build threads, 0 = all cores
};

class EmbreeAccel {
 public:
  explicit EmbreeAccel(const AccelOptions& options = {});
  ~EmbreeAccel();
  EmbreeAccel(const EmbreeAccel&) = delete;
  EmbreeAccel& operator=(const EmbreeAccel&) = delete;

  /// Top-level geometry, already in render space.
  void add_mesh(uint32_t object, const AccelMesh& mesh);
  void add_sphere(uint32_t object, const AccelSphere* sphere);
  void add_disk(uint32_t object, const AccelDisk* disk);

  /// A prototype is built once in its own BVH and placed by add_instance.
  uint32_t add_mesh_prototype(const AccelMesh& mesh);
  uint32_t add_sphere_prototype(const AccelSphere* sphere);
  uint32_t add_disk_prototype(const AccelDisk* disk);
  /// render_from_object is a column-major 3x4 affine matrix (12 floats).
  void add_instance(uint32_t object, uint32_t prototype, const float* render_from_object);
  /// A moving instance with steps evenly spaced over ray times [0, 1].
  void add_motion_instance(uint32_t object, uint32_t prototype, const std::vector<InstanceStep>& steps);

  /// Builds the BVHs; no add_* after this.
  void commit();

  bool intersect(const Ray& ray, RawHit& hit) const;
  bool occluded(const Ray& ray) const;
  /// Closest hits of n <= 16 rays in one rtcIntersect16 packet; hit[i] says which hit. coherent:
  /// Embree's hint for rays of nearby origins and directions (camera rays); the hits are the same.
  void intersect16(const Ray* rays, int n, RawHit* hits, bool* hit, bool coherent = true) const;
  /// Occlusion of n <= 16 shadow rays in one rtcOccluded16 packet.
  void occluded16(const Ray* rays, int n, bool* blocked) const;

  /// Bytes Embree holds now (BVHs and geometry copies), from its memory monitor.
  size_t memory_bytes() const;
  /// Seconds spent in Embree's BVH builds (prototypes as they are added, the top level in commit).
  double build_seconds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace lancer
