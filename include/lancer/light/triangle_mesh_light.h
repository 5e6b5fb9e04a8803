// An emissive triangle mesh: a triangle chosen by area, then a point on it by area or by solid
// angle (spherical triangles, Arvo 1995).
#pragma once

#include "lancer/light/area_emission.h"
#include "lancer/light/light_sample.h"
#include "lancer/light/light_sampling.h"

#include <vector>

namespace lancer {

struct EmitterTriangle {
  Vec3 p0{0.0f}, p1{0.0f}, p2{0.0f};
  Vec3 n{0.0f, 0.0f, 1.0f};  // front side: the winding's normal, turned to the vertex normals' side
  Vec2 uv0{0.0f}, uv1{0.0f}, uv2{0.0f};
  float area = 0.0f;
};

struct TriangleMeshLight {
  AreaEmission emission;
  std::vector<EmitterTriangle> triangles;  // triangle i = primitive i of the mesh (zero-area ones too)
  std::vector<float> cdf;                  // by area
  float area = 0.0f;
};

void prepare(TriangleMeshLight& l);
/// u_pick chooses the triangle.
LightSample sample(const TriangleMeshLight& l, const std::vector<Texture>& textures, const Vec3& x, const Vec2& u,
                   float u_pick, LightSampling strategy);
float pdf(const TriangleMeshLight& l, const Vec3& x, const LightHit& y, LightSampling strategy);
/// The nearest triangle the ray meets.
bool intersect(const TriangleMeshLight& l, const Vec3& x, const Vec3& wi, LightHit& hit);
inline float power(const TriangleMeshLight& l) { return emission_power(l.emission, l.area); }

}  // namespace lancer
