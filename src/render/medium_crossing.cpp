// Medium crossings at dielectric boundaries.
#include "lancer/render/medium_crossing.h"

namespace lancer {
namespace {

float ior_of(const std::vector<Material>& materials, uint32_t id) { return id == MediumStack::none ? 1.0f : materials[id].ior; }

}  // namespace

MediumCrossing cross_boundary(const std::vector<Material>& materials, const MediumStack& before, uint32_t id, bool entering) {
  MediumCrossing c;
  c.after = before;
  if (entering) {
    c.after.push(id, materials[id].priority);
  } else if (before.contains(id)) {
    c.after.remove(id);
  } else {
    // leaving a medium the ray did not know it was in: take it as the medium on this side
    c.eta_i = materials[id].ior;
    c.eta_t = ior_of(materials, before.top());
    return c;
  }
  c.real = before.top() != c.after.top();
  c.eta_i = ior_of(materials, before.top());
  c.eta_t = ior_of(materials, c.after.top());
  return c;
}

}  // namespace lancer
