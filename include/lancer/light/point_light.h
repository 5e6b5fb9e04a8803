// Point and spot lights (delta positions): inverse-square falloff, the glTF spot cone and range
// window.
#pragma once

#include "lancer/light/light_sample.h"

namespace lancer {

struct PointLight {
  Vec3 position{0.0f};
  Rgb intensity{1.0f};  // radiant intensity I [W/sr]
  float range = 0.0f;   // no light beyond this distance (0 = unlimited)
};

struct SpotLight {
  Vec3 position{0.0f};
  Vec3 direction{0.0f, -1.0f, 0.0f};  // the spot's axis (unit)
  Rgb intensity{1.0f};
  float cos_inner = 1.0f;  // full intensity inside this cone
  float cos_outer = 0.0f;  // no light outside this cone
  float range = 0.0f;
};

/// The KHR_lights_punctual range window: clamp(1 - (d / range)^4, 0, 1) (1 when range is 0).
float range_window(float distance, float range);
/// The glTF smooth spot falloff: clamp((cos - cos_outer) / (cos_inner - cos_outer), 0, 1)^2.
float spot_falloff(float cos_theta, float cos_inner, float cos_outer);

LightSample sample(const PointLight& l, const Vec3& x);
LightSample sample(const SpotLight& l, const Vec3& x);
inline float power(const PointLight& l) { return 4.0f * pi * luminance(l.intensity); }
inline float power(const SpotLight& l) { return 4.0f * pi * luminance(l.intensity); }

}  // namespace lancer
