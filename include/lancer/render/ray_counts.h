// Rays traced by type, counted per thread and summed at the end of a render.
#pragma once

#include <cstdint>

namespace lancer {

struct RayCounts {
  uint64_t camera = 0;
  uint64_t shadow = 0;
  uint64_t reflection = 0;
  uint64_t refraction = 0;
  uint64_t nonfinite_samples = 0;  // samples whose radiance was NaN/Inf (dropped, reported)
  double truncated_weight = 0.0;   // path weight (luminance) of specular rays cut by max_depth or min_weight
  uint64_t recursive_paths = 0;    // wavefront integrator: samples it handed to the recursive one

  uint64_t total() const { return camera + shadow + reflection + refraction; }

  RayCounts& operator+=(const RayCounts& o) {
    camera += o.camera;
    shadow += o.shadow;
    reflection += o.reflection;
    refraction += o.refraction;
    nonfinite_samples += o.nonfinite_samples;
    truncated_weight += o.truncated_weight;
    recursive_paths += o.recursive_paths;
    return *this;
  }
};

}  // namespace lancer
