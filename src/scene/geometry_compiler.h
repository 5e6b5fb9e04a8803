// Adds the scene's shapes to its compiled form (render-space geometry, hit filters, BVH objects).
#pragma once

#include "scene/compiled_scene.h"

#include <map>
#include <utility>
#include <vector>

namespace lancer {

class GeometryCompiler {
 public:
  /// compiled.origin must be set: render space is world space shifted by -origin.
  GeometryCompiler(const Scene& scene, Scene::Compiled& compiled);
  /// Appends shape as the next object (its id is the index in compiled.objects).
  void add(const Shape& shape);

 private:
  void add_moving(uint32_t id, const Shape& shape, CompiledObject& object);
  void add_mesh(uint32_t id, const Shape& shape, const DMat4& m, CompiledObject& object);
  void add_sphere(uint32_t id, const Shape& shape, const DMat4& m, CompiledObject& object);
  void add_disk(uint32_t id, const Shape& shape, const DMat4& m, CompiledObject& object);
  void place_instance(uint32_t id, uint32_t prototype, const DMat4& m, CompiledObject& object);
  bool filtered(uint32_t material) const;
  const HitFilter* hit_filter(const CompiledMesh& mesh, uint32_t material);

  const Scene& m_scene;
  Scene::Compiled& m_c;
  DMat4 m_render_from_world{1.0};
  bool m_shutter = false;
  std::vector<int> m_uses;  // shapes per mesh: a mesh used once is baked, else instanced
  std::map<std::pair<uint32_t, int>, std::pair<uint32_t, uint32_t>> m_prototypes;  // -> (accel prototype, compiled mesh)
};

}  // namespace lancer
