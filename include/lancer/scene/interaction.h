// What a ray hit: the point with its floating-point error bound, normals, uv and material.
#pragma once

#include "lancer/core/math.h"
#include "lancer/scene/material.h"

#include <cstdint>

namespace lancer {

struct SurfaceInteraction {
  Vec3 p{0.0f};        // hit point, render space
  Vec3 p_error{0.0f};  // per-axis bound on |p - exact hit point|
  Vec3 p_shadow{0.0f}; // shadow-ray origin moved towards the smooth surface the shading normals
                       // describe (Hanika 2021); equals p on flat-shaded and analytic shapes
  Vec3 ng{0.0f};       // unit geometric normal, front side by winding (outward for spheres)
  Vec3 ns{0.0f};       // unit shading normal, on the same side as ng
  Vec2 uv{0.0f};
  Vec2 uv1{0.0f};      // the mesh's second uv set (zero when it has none)
  Vec4 color{1.0f};    // vertex colour (one when the mesh has none)
  Vec4 tangent{0.0f};  // shading tangent (xyz, along +u) and bitangent sign (w); zero when the mesh has none
  float t = 0.0f;      // ray parameter of the hit
  float time = 0.0f;   // shutter time of the ray that found it
  uint32_t material = 0;
  uint32_t object = 0;
  uint32_t primitive = 0;

  /// The uv a texture slot reads here: its set, transformed.
  Vec2 uv_of(const UvMapping& m) const { return m.apply(m.set == 1 ? uv1 : uv); }
};

}  // namespace lancer
