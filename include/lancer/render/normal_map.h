// Tangent-space normal mapping (glTF convention: +Y up in the texture, scale on x and y).
#pragma once

#include "lancer/scene/interaction.h"
#include "lancer/scene/texture.h"

namespace lancer {

/// Replaces si.ns by the normal map's normal (read at uv, the normal slot's uv) in the (tangent,
/// bitangent, ns) frame; no change without a tangent. The result stays on the side of ng.
void apply_normal_map(const Texture& map, const Vec2& uv, float scale, SurfaceInteraction& si);

}  // namespace lancer
