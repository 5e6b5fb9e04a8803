// The scene: what the loaders fill in (world space), then commit() builds render space and the BVH.
#pragma once

#include "lancer/accel/embree_accel.h"
#include "lancer/core/ray.h"
#include "lancer/scene/camera.h"
#include "lancer/scene/environment.h"
#include "lancer/light/light.h"
#include "lancer/scene/interaction.h"
#include "lancer/scene/light.h"
#include "lancer/scene/material.h"
#include "lancer/scene/medium_stack.h"
#include "lancer/scene/mesh.h"
#include "lancer/scene/render_settings.h"
#include "lancer/scene/shape.h"
#include "lancer/texture/texture.h"

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace lancer {

struct Bounds3 {
  DVec3 lo{std::numeric_limits<double>::infinity()};
  DVec3 hi{-std::numeric_limits<double>::infinity()};
  void extend(const DVec3& p) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
  bool empty() const { return lo.x > hi.x; }
};

/// Counts for `lancer info`, in world space.
struct SceneSummary {
  size_t shapes = 0;
  size_t triangles = 0;  // with instancing expanded
  size_t unique_triangles = 0;
  size_t spheres = 0;
  size_t disks = 0;
  size_t emitters = 0;  // shapes whose material emits (area lights)
  size_t instanced_shapes = 0;
  size_t lights = 0;
  size_t materials = 0;
  Bounds3 bounds;
};

class Scene {
 public:
  Scene();
  ~Scene();
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;

  // description, filled by the loaders (world space)
  std::string source = "<built-in>";
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Light> lights;
  std::vector<TriangleMesh> meshes;
  std::vector<Sphere> spheres;
  std::vector<Disk> disks;
  std::vector<Shape> shapes;
  Camera camera;
  RenderSettings render;
  Environment environment;  // enabled: escaping rays see it and it lights the scene

  SceneSummary summary() const;

  /// Moves everything into render space (world space shifted so the camera is at the origin,
  /// computed in double precision) and builds the BVH. The description must not change after.
  void commit(const AccelOptions& options = {});
  bool committed() const { return m_compiled != nullptr; }

  // after commit
  DVec3 render_origin() const;  // world position of the render-space origin
  /// Every light in render space: the delta lights, then an area light for each shape whose
  /// material emits (unless it moves or is an ellipsoid: visible, not sampled; a warning says so).
  const std::vector<RenderLight>& render_lights() const;
  const std::vector<uint32_t>& area_lights() const;     // indices into render_lights()
  const std::vector<float>& area_light_power_cdf() const;  // cumulative power of area_lights(), normalised
  int32_t light_of_object(uint32_t object) const;       // index into render_lights(), or -1
  int32_t environment_light() const;                    // index into render_lights(), or -1
  const CameraRays& camera_rays() const;
  /// Whether rays need a time: something moves during a shutter interval of non-zero length.
  bool has_motion() const;
  /// The dielectric volumes the camera is inside (camera rays start in them).
  const MediumStack& camera_media() const;
  bool intersect(const Ray& ray, SurfaceInteraction& si) const;
  bool occluded(const Ray& ray) const;
  /// The interaction for a hit the accel found along ray (intersect() = accel query + this).
  void interaction(const Ray& ray, const RawHit& hit, SurfaceInteraction& si) const;
  /// The BVH (after commit), for the bench's ray replay and memory figures.
  const EmbreeAccel& accel() const;

 private:
  struct Compiled;
  friend class GeometryCompiler;
  void build_lights(Compiled& c) const;
  void find_camera_media();
  std::unique_ptr<Compiled> m_compiled;
};

}  // namespace lancer
