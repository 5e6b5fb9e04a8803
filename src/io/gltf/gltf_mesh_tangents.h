// Private to src/io/gltf: per-vertex tangents from uv derivatives, for normal maps without a
// TANGENT attribute (Lengyel's method; close to, not bit-equal with, MikkTSpace).
#pragma once

#include "lancer/scene/mesh.h"

namespace lancer::gltf {

/// Fills mesh.tangents (xyz along +u, w = handedness); needs uvs; no-op without them.
void generate_tangents(TriangleMesh& mesh);

}  // namespace lancer::gltf
