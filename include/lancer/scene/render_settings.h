// Image and integrator settings read from the scene's render block (the CLI may override them).
#pragma once

#include "lancer/core/color.h"
#include "lancer/scene/emitter.h"

#include <cstdint>
#include <string>

namespace lancer {

struct RenderSettings {
  int width = 512;
  int height = 512;
  int spp = 16;
  int max_depth = 8;   // primary ray = depth 0; a hit at depth d spawns specular rays if d < max_depth
  uint32_t seed = 0;
  Rgb background{0.0f};  // radiance of rays that leave the scene
  std::string sampler = "stratified";   // regular, stratified, independent, sobol
  std::string filter = "box";           // box, tent, gaussian, mitchell
  float filter_radius = 0.0f;           // pixels; 0 = the filter's customary radius
  int light_samples = 1;                // shadow rays per area light per shading point
  LightSampling light_sampling = LightSampling::SolidAngle;
  int glossy_samples = 4;               // lobe rays at the first glossy hit of a path
  double shutter_open = 0.0;            // seconds; motion is blurred over [open, close]
  double shutter_close = 0.0;
};

}  // namespace lancer
