// Resource limits checked before a render starts, so that a too-large request fails with a clear
// message instead of deep inside an allocation.
#pragma once

#include "lancer/scene/scene.h"

#include <cstdint>

namespace lancer::app {

/// Physical memory of this machine, in bytes.
uint64_t physical_memory();

/// Throws UsageError when the image, sample counts or geometry exceed what this machine can
/// hold or what the sampler can index.
/// aovs: the aov:: bits the film keeps (double sums per pixel).
void check_render_limits(const Scene& scene, bool track_variance, uint8_t aovs = 0);

}  // namespace lancer::app
