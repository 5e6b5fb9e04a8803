// A rectangular area light, sampled by area or by solid angle (spherical rectangles, Urena et al.
// 2013); its texture is read at the uvs of the quad mesh it came from.
#pragma once

#include "lancer/light/area_emission.h"
#include "lancer/light/light_sample.h"
#include "lancer/light/light_sampling.h"
#include "lancer/light/spherical_sampling.h"

#include <array>

namespace lancer {

struct RectangleLight {
  AreaEmission emission;
  // corner + a edge_u + b edge_v, (a, b) in [0, 1]^2, orthogonal edges; front = cross(edge_u, edge_v)
  Vec3 corner{0.0f}, edge_u{1.0f, 0.0f, 0.0f}, edge_v{0.0f, 1.0f, 0.0f};
  std::array<Vec2, 4> uv{};  // uvs of the quad's vertices p0..p3 (mesh triangles 0-1-2, 0-2-3)
  bool swapped = false;      // edge_u runs along p3 - p0 and edge_v along p1 - p0
  Vec3 normal{0.0f, 0.0f, 1.0f};
  float area = 0.0f;
  RectangleFrame frame;  // of the edges, for solid-angle sampling (it does not depend on the shading point)
};

/// Fills normal, area and frame from the edges.
void prepare(RectangleLight& l);
/// The mesh uv of the point at rectangle coordinates (a, b), as a ray hit would interpolate it.
Vec2 rectangle_uv(const RectangleLight& l, const Vec2& ab);

LightSample sample(const RectangleLight& l, const std::vector<Texture>& textures, const Vec3& x, const Vec2& u,
                   LightSampling strategy);
float pdf(const RectangleLight& l, const Vec3& x, const LightHit& y, LightSampling strategy);
bool intersect(const RectangleLight& l, const Vec3& x, const Vec3& wi, LightHit& hit);
inline float power(const RectangleLight& l) { return emission_power(l.emission, l.area); }

}  // namespace lancer
