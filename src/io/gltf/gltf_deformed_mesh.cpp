// A skinned and/or morphed primitive on one node: morph, then skin, at every sample time; the
// first time gives the mesh (with normals and tangents), the others its vertex motion steps.
#include "io/gltf/gltf_context.h"
#include "io/gltf/gltf_morph.h"
#include "io/gltf/gltf_primitive.h"
#include "io/gltf/gltf_skin.h"
#include "lancer/core/error.h"

#include <fmt/format.h>

namespace lancer::gltf {

uint32_t deformed_mesh(Context& c, int node, int mesh_index, int prim_index) {
  const tinygltf::Node& n = c.model.nodes[size_t(node)];
  const TriangleMesh base = read_primitive(c, mesh_index, prim_index);
  const MorphTargets targets = read_morph_targets(c, mesh_index, prim_index, base.positions.size());
  const bool skinned = n.skin >= 0;
  if (skinned && size_t(n.skin) >= c.model.skins.size()) {
    throw SceneError(fmt::format("{}: skin {} does not exist", where(c, "nodes", node, n.name), n.skin));
  }
  SkinInfluences influences;
  if (skinned) influences = read_influences(c, mesh_index, prim_index, base.positions.size(), c.model.skins[size_t(n.skin)].joints.size());
  TriangleMesh out;
  for (size_t k = 0; k < c.times.size(); ++k) {
    TriangleMesh m = k == 0 ? base : TriangleMesh{};
    if (k > 0) m.positions = base.positions;
    if (targets.count() > 0) apply_morph(targets, morph_weights(c, node, k, targets.count()), k == 0, m);
    // vertices with no influence stay where the node would put them (skinned meshes ignore the node transform otherwise)
    if (skinned) skin_mesh(influences, joint_matrices(c, n.skin, k), world_poses(c, node)[k], k == 0, m);
    if (k == 0) {
      out = std::move(m);
    } else {
      if (out.motion_positions.empty()) out.motion_positions.push_back(out.positions);
      out.motion_positions.push_back(std::move(m.positions));
    }
  }
  // vertex motion only when something moves
  bool moving = false;
  for (const auto& step : out.motion_positions) moving |= step != out.positions;
  if (!moving) out.motion_positions.clear();
  finish_tangents(c, out, material_for(c, c.model.meshes[size_t(mesh_index)].primitives[size_t(prim_index)].material));
  out.name = n.name.empty() ? out.name : n.name;
  const uint32_t id = uint32_t(c.scene.meshes.size());
  c.scene.meshes.push_back(std::move(out));
  return id;
}

}  // namespace lancer::gltf
