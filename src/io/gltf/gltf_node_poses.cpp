// Node transforms at the sample times: local (animated or static) and world (through parents,
// for skin joints anywhere in the file).
#include "io/gltf/gltf_context.h"
#include "lancer/core/error.h"

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace lancer::gltf {
namespace {

DMat4 static_local(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    DMat4 m;
    for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = n.matrix[size_t(i)];  // glTF is column-major too
    return m;
  }
  DMat4 m(1.0);
  if (n.translation.size() == 3) m = glm::translate(m, DVec3(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4) m *= glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
  if (n.scale.size() == 3) m = glm::scale(m, DVec3(n.scale[0], n.scale[1], n.scale[2]));
  return m;
}

}  // namespace

DMat4 local_at(const Context& c, int node, size_t k) {
  const tinygltf::Node& n = c.model.nodes[size_t(node)];
  const auto anim = c.animations.find(node);
  if (anim == c.animations.end() || !anim->second.moves_node()) return static_local(n);
  return animated_local(n, anim->second, c.times[k]);
}

const Poses& world_poses(Context& c, int node) {
  if (auto it = c.world_poses.find(node); it != c.world_poses.end()) return it->second;
  // walk up to the root, then compose down (no recursion: deep skeletons are fine)
  std::vector<int> chain;
  for (int n = node; n >= 0 && !c.world_poses.count(n); n = c.parents[size_t(n)]) {
    if (chain.size() > c.model.nodes.size()) {
      throw SceneError(fmt::format("{}: the node hierarchy has a cycle", where(c, "nodes", node, c.model.nodes[size_t(node)].name)));
    }
    chain.push_back(n);
  }
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const int parent = c.parents[size_t(*it)];
    Poses w(c.times.size());
    for (size_t k = 0; k < w.size(); ++k) w[k] = (parent >= 0 ? c.world_poses.at(parent)[k] : c.world_from_file) * local_at(c, *it, k);
    for (size_t k = 0; k < w.size(); ++k)
      for (int i = 0; i < 16; ++i)
        if (!std::isfinite(w[k][i / 4][i % 4])) {
          throw SceneError(where(c, "nodes", *it, c.model.nodes[size_t(*it)].name) + ": transform is not finite");
        }
    c.world_poses[*it] = std::move(w);
  }
  return c.world_poses.at(node);
}

}  // namespace lancer::gltf
