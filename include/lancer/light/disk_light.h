// A disk area light, sampled uniformly by area (concentric polar mapping).
#pragma once

#include "lancer/light/area_emission.h"
#include "lancer/light/light_sample.h"
#include "lancer/light/light_sampling.h"

namespace lancer {

struct DiskLight {
  AreaEmission emission;
  Vec3 center{0.0f};
  Vec3 normal{0.0f, 0.0f, 1.0f};  // front side
  Vec3 tangent{1.0f, 0.0f, 0.0f}, bitangent{0.0f, 1.0f, 0.0f};  // orthonormal_basis(normal), as hits use
  float radius = 0.0f;
  float area = 0.0f;
};

void prepare(DiskLight& l);
LightSample sample(const DiskLight& l, const std::vector<Texture>& textures, const Vec3& x, const Vec2& u, LightSampling strategy);
float pdf(const DiskLight& l, const Vec3& x, const LightHit& y, LightSampling strategy);
bool intersect(const DiskLight& l, const Vec3& x, const Vec3& wi, LightHit& hit);
inline float power(const DiskLight& l) { return emission_power(l.emission, l.area); }

}  // namespace lancer
