// Private to src/io/gltf: per-vertex tangents for normal maps: generated from uv derivatives when
// there is no TANGENT attribute (angle-weighted, glTF's handedness; close to, not bit-equal with,
// MikkTSpace, which also splits vertices where the handedness changes), or
// re-expressed for the normal texture's KHR_texture_transform.
#pragma once

#include "lancer/scene/material.h"
#include "lancer/scene/mesh.h"

namespace lancer::gltf {

/// Fills mesh.tangents (xyz along +u', w = handedness) for the uvs u' the normal map reads
/// (map's set, transformed); no-op without those uvs.
void generate_tangents(TriangleMesh& mesh, const UvMapping& map = {});

/// Given tangents (along +u of the untransformed uvs) re-expressed along +u' of uvs transformed
/// by map's linear part: T' = dp/du' = (d T - c B) / det, B' = (a B - b T) / det for
/// u' = a u + b v, v' = c u + d v, with B = w cross(N, T); w' = the handedness of (N, T', B').
void transform_tangents(TriangleMesh& mesh, const UvMapping& map);

}  // namespace lancer::gltf
