// Rays waiting for one batched query, traced by Embree 16 at a time: closest hits for
// extension rays, occlusion for shadow rays. The answers do not depend on how the rays are
// grouped into packets (static scenes), so a batch's results equal one-by-one queries.
#pragma once

#include "lancer/accel/embree_accel.h"
#include "lancer/core/ray.h"

#include <cstdint>
#include <vector>

namespace lancer {

/// Closest-hit queries: rays in, hits out (hit[i] != 0 when ray i hit something).
struct HitQueue {
  std::vector<Ray> rays;
  std::vector<RawHit> hits;
  std::vector<uint8_t> hit;

  void clear() { rays.clear(); }
  /// Traces every queued ray in rtcIntersect16 packets; coherent: Embree's hint for camera rays.
  void trace(const EmbreeAccel& accel, bool coherent);
};

/// Occlusion queries: blocked[i] != 0 when something lies on shadow ray i.
struct ShadowQueue {
  std::vector<Ray> rays;
  std::vector<uint32_t> owner;  // the caller's index for each ray (its light-sample slot)
  std::vector<uint8_t> blocked;

  void clear() {
    rays.clear();
    owner.clear();
  }
  void push(const Ray& ray, uint32_t who) {
    rays.push_back(ray);
    owner.push_back(who);
  }
  /// Traces every queued ray in rtcOccluded16 packets (incoherent: see EmbreeAccel::occluded16).
  void trace(const EmbreeAccel& accel);
};

}  // namespace lancer
