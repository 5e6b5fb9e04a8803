// Which media a ray crossing a dielectric boundary goes from and to, with priorities for nested
// and overlapping volumes (Schmidt & Budge 2002): a crossing that does not change the
// highest-priority medium is not real, and the ray passes on unbent.
#pragma once

#include "lancer/scene/material.h"
#include "lancer/scene/medium_stack.h"

#include <vector>

namespace lancer {

struct MediumCrossing {
  float eta_i = 1.0f, eta_t = 1.0f;  // indices on the ray's side and beyond
  MediumStack after;                 // the media beyond
  bool real = true;
};

/// Crossing material id's boundary, entering it (from its front) or leaving it.
MediumCrossing cross_boundary(const std::vector<Material>& materials, const MediumStack& before, uint32_t id, bool entering);

}  // namespace lancer
