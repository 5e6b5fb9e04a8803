// Lambertian reflection with an optional normalised Blinn-Phong highlight (the classic Whitted
// material): both lobes are lit through light sampling only; sample() draws cosine directions.
#pragma once

#include "lancer/bsdf/bsdf_sample.h"

namespace lancer {

struct DiffuseBsdf {
  Rgb albedo{0.8f};
  Rgb highlight{0.0f};   // Blinn-Phong colour (0 = none)
  float exponent = 0.0f; // Blinn-Phong exponent
};

constexpr uint8_t lobes(const DiffuseBsdf&) { return lobe::diffuse | lobe::reflection; }
/// f(wo, wi) cos(theta_i).
Rgb eval(const DiffuseBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask = lobe::all);
float pdf(const DiffuseBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask = lobe::all);
BsdfSample sample(const DiffuseBsdf& b, const Vec3& wo, float u1, const Vec2& u2, uint8_t mask = lobe::all);

}  // namespace lancer
