// The environment as loaded: what rays that leave the scene see, and a light for every surface
// (a constant radiance or an equirectangular image; docs/scene-format.md).
#pragma once

#include "lancer/core/color.h"

#include <string>
#include <vector>

namespace lancer {

struct Environment {
  bool enabled = false;
  Rgb radiance{1.0f};      // the constant radiance, or a factor on the image
  float scale = 1.0f;
  double rotate_y_degrees = 0.0;  // rotation of the environment about +y
  // an equirectangular image (linear RGB, row 0 at the zenith); empty = constant
  int width = 0, height = 0;
  std::vector<Rgb> texels;
  std::string source;      // where it came from (a file, "built-in studio"), for messages
};

}  // namespace lancer
