// Delta lights as loaded: point, spot and directional, in world space (render forms: light/).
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

}  // namespace lancer
