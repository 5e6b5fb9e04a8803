// Image and integrator settings read from the scene's render block (the CLI may override them).
#pragma once

#include "lancer/core/color.h"

#include <cstdint>

namespace lancer {

struct RenderSettings {
  int width = 512;
  int height = 512;
  int spp = 16;
  int max_depth = 8;   // primary ray = depth 0; a hit at depth d spawns specular rays if d < max_depth
  uint32_t seed = 0;
  Rgb background{0.0f};  // radiance of rays that leave the scene
};

}  // namespace lancer
