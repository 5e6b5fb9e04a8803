// Private to src/io/gltf: linear-blend skinning (glTF 2.0 spec 3.7.3): JOINTS_n / WEIGHTS_n,
// inverse bind matrices and the joints' world poses at each sample time.
#pragma once

#include "io/gltf/gltf_context.h"

#include <cstdint>
#include <vector>

namespace lancer::gltf {

/// Per-vertex influences (every JOINTS_n / WEIGHTS_n pair), weights normalised to sum 1; a
/// vertex whose weights are all zero (or whose joints do not exist) has none.
struct SkinInfluences {
  std::vector<uint32_t> first;  // vertex v's influences are [first[v], first[v + 1])
  std::vector<uint32_t> joint;  // index into the skin's joints
  std::vector<float> weight;
};

SkinInfluences read_influences(const Context& c, int mesh, int primitive, size_t vertex_count, size_t joint_count);

/// world(joint_j) x inverseBindMatrix_j at sample time k, for every joint of the skin (missing
/// inverse bind matrices are the identity).
std::vector<DMat4> joint_matrices(Context& c, int skin, size_t k);

/// Moves the mesh's vertices to world space: p' = sum_j w_j M_j p; normals by the cofactor of
/// the blended matrix, tangents by the blended matrix, when with_frames. Vertices without
/// influences are placed by `fallback` (the mesh node's own world transform).
void skin_mesh(const SkinInfluences& inf, const std::vector<DMat4>& joints, const DMat4& fallback, bool with_frames,
               TriangleMesh& mesh);

}  // namespace lancer::gltf
