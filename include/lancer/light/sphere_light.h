// A spherical area light, sampled by area or uniformly in the cone it subtends.
#pragma once

#include "lancer/light/area_emission.h"
#include "lancer/light/light_sample.h"
#include "lancer/light/light_sampling.h"

namespace lancer {

struct SphereLight {
  AreaEmission emission;  // emitted outwards (two_sided: also inwards)
  Vec3 center{0.0f};
  float radius = 0.0f;
  float area = 0.0f;
};

void prepare(SphereLight& l);
LightSample sample(const SphereLight& l, const std::vector<Texture>& textures, const Vec3& x, const Vec2& u, LightSampling strategy);
float pdf(const SphereLight& l, const Vec3& x, const LightHit& y, LightSampling strategy);
bool intersect(const SphereLight& l, const Vec3& x, const Vec3& wi, LightHit& hit);
inline float power(const SphereLight& l) { return emission_power(l.emission, l.area); }

}  // namespace lancer
