// What every BSDF returns: lobe flags, a sampled direction with its weight and density, and the
// delta lobes a Whitted integrator traces by splitting. All directions are in the local shading
// frame (n = +z) with wo on the +z side; transmitted directions have wi.z < 0.
#pragma once

#include "lancer/core/color.h"
#include "lancer/core/math.h"

#include <cstdint>

namespace lancer {

/// Lobe flags (a BSDF has a set of them; eval, pdf and sample take a mask).
namespace lobe {
constexpr uint8_t reflection = 1;
constexpr uint8_t transmission = 2;
/// Smooth lobes lit through light sampling only (Lambert, the Blinn-Phong highlight).
constexpr uint8_t diffuse = 4;
/// Microfacet lobes: light-sampled and traced by sampling, combined by MIS.
constexpr uint8_t glossy = 8;
/// Perfect specular lobes: traced, never light-sampled.
constexpr uint8_t delta = 16;
constexpr uint8_t all = 31;
}  // namespace lobe

/// A sampled direction: weight = f cos / pdf (for delta lobes: the lobe's weight, pdf = 1).
struct BsdfSample {
  Vec3 wi{0.0f};
  Rgb weight{0.0f};
  float pdf = 0.0f;  // solid angle density; 0 = no sample
  uint8_t lobe = 0;  // flags of the lobe it came from
  explicit operator bool() const { return pdf > 0.0f; }
};

/// The delta lobes of a surface, traced by splitting (Whitted): a reflection and a transmission
/// at most; `lobe` tells which.
struct DeltaLobes {
  int count = 0;
  BsdfSample lobes[2];
  void add(const Vec3& wi, const Rgb& weight, uint8_t kind) {
    if (max_component(weight) <= 0.0f) return;
    lobes[count++] = {wi, weight, 1.0f, uint8_t(kind | lobe::delta)};
  }
};

/// Cosine-weighted hemisphere direction (Malley) from u in [0, 1)^2, and its density.
inline Vec3 cosine_hemisphere(const Vec2& u) {
  const float r = std::sqrt(u.x), phi = 2.0f * pi * u.y;
  return Vec3(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1.0f - u.x)));
}
inline float cosine_hemisphere_pdf(float cos_theta) { return cos_theta > 0.0f ? cos_theta * inv_pi : 0.0f; }

}  // namespace lancer
