// Delta lights: point, spot and directional. World-space description plus the render-space form.
#pragma once

#include "lancer/core/color.h"
#include "lancer/core/math.h"

#include <cstdint>
#include <string>

namespace lancer {

enum class LightKind : uint8_t { Point, Spot, Directional };

/// A light as loaded, in world space (double precision, before the camera-relative shift).
struct Light {
  std::string name;
  LightKind kind = LightKind::Point;
  DVec3 position{0.0};
  DVec3 direction{0.0, -1.0, 0.0};  // spot axis / direction the light travels (unit)
  Rgb intensity{1.0f};              // point, spot: radiant intensity I [W/sr]; directional: irradiance E
  float cos_inner = 1.0f;           // spot: full intensity inside this cone
  float cos_outer = 0.0f;           // spot: no light outside this cone
  float range = 0.0f;               // point, spot: no light beyond this distance (0 = unlimited)
};

/// A light in render space, ready for sampling.
struct RenderLight {
  LightKind kind = LightKind::Point;
  Vec3 position{0.0f};
  Vec3 direction{0.0f, -1.0f, 0.0f};
  Rgb intensity{1.0f};
  float cos_inner = 1.0f;
  float cos_outer = 0.0f;
  float range = 0.0f;
};

/// Incident light at a point: unit direction towards the light, irradiance on a surface facing
/// it, and the shadow-ray target (a point, or a direction at infinity).
struct LightSample {
  Vec3 wi{0.0f};
  Rgb irradiance{0.0f};
  Vec3 target{0.0f};
  bool at_infinity = false;
};

/// Samples a delta light from render-space point p; irradiance is zero when p gets no light.
LightSample sample_light(const RenderLight& light, const Vec3& p);

/// The glTF range window: clamp(1 - (d / range)^4, 0, 1)^2 (1 when range is 0).
float range_window(float distance, float range);

/// The glTF smooth spot falloff: clamp((cos - cos_outer) / (cos_inner - cos_outer), 0, 1)^2.
float spot_falloff(float cos_theta, float cos_inner, float cos_outer);

}  // namespace lancer
