// Private to src/io/gltf: morph targets (POSITION, NORMAL, TANGENT deltas) and their weights
// (node.weights, else mesh.weights, else 0; animated weights at each sample time).
#pragma once

#include "io/gltf/gltf_context.h"

#include <vector>

namespace lancer::gltf {

struct MorphTargets {
  std::vector<std::vector<Vec3>> positions, normals, tangents;  // per target: empty or one delta per vertex
  size_t count() const { return positions.size(); }
};

/// The primitive's targets; deltas must have one element per vertex (sparse accessors are fine).
MorphTargets read_morph_targets(const Context& c, int mesh, int primitive, size_t vertex_count);

/// The weights of `node`'s mesh at sample time k, one per target (missing ones are 0).
std::vector<double> morph_weights(const Context& c, int node, size_t k, size_t target_count);

/// mesh += sum_i w_i target_i; normals and tangents too when with_frames (then renormalised).
void apply_morph(const MorphTargets& targets, const std::vector<double>& weights, bool with_frames, TriangleMesh& mesh);

}  // namespace lancer::gltf
