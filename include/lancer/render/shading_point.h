// One shading point per hit: the side the ray arrives from, the normal map, the shading frame and
// the shadow-terminator lift, settled once in one place for every kind of surface.
#pragma once

#include "lancer/core/frame.h"
#include "lancer/scene/interaction.h"
#include "lancer/scene/material.h"
#include "lancer/texture/texture.h"

#include <vector>

namespace lancer {

struct ShadingPoint {
  SurfaceInteraction si;  // the hit as found (its normals on the front side); p, p_error spawn rays
  Vec3 wo{0.0f};          // unit direction back along the ray
  bool front = true;      // wo on the front side (that of the vertex normals, else of the winding)
  Vec3 ng{0.0f}, ns{0.0f};  // geometric and shading normal (after the normal map), turned to wo's side
  Frame frame;            // the BSDF's local frame: around ns, or around ng when wo is below ns
  Vec3 p_shadow{0.0f};    // shadow-ray origin: Hanika's lifted point on the front of smooth meshes, else p

  bool lifted() const { return p_shadow != si.p; }
  Vec3 to_local(const Vec3& w) const { return frame.to_local(w); }
  Vec3 to_world(const Vec3& w) const { return frame.to_world(w); }
};

/// The shading point of hit si seen along -wo, for material m (its normal map, if any).
/// terminator_fix = false keeps shadow rays at p (for comparison).
ShadingPoint make_shading_point(const SurfaceInteraction& si, const Vec3& wo, const Material& m,
                                const std::vector<Texture>& textures, bool terminator_fix = true);

/// Replaces si.ns by the normal map's normal (read at uv, the normal slot's uv) in the (tangent,
/// bitangent, ns) frame (glTF: +Y up in the texture, scale on x and y); no change without a
/// tangent. The result stays on ng's side.
void apply_normal_map(const Texture& map, const Vec2& uv, float scale, SurfaceInteraction& si);

}  // namespace lancer
