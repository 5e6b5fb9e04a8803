// Replaying recorded rays through Embree with no shading: the traversal ceiling for a ray mix.
#pragma once

#include "lancer/accel/embree_accel.h"
#include "lancer/accel/ray_recorder.h"

#include <cstdint>
#include <vector>

namespace lancer {

enum class ReplaySet : uint8_t {
  All,           // every recorded query, in the recorded order, one ray at a time
  Camera,        // camera rays only, one at a time
  CameraPacket,  // camera rays only, 16 consecutive ones per rtcIntersect16
  Shadow,        // shadow rays only, one at a time
  ShadowPacket,  // shadow rays only, 16 consecutive ones per rtcOccluded16
};

const char* replay_set_name(ReplaySet set);

struct ReplayResult {
  uint64_t rays = 0;
  uint64_t hits = 0;  // closest-hit queries that hit + shadow queries that were blocked
  double seconds = 0.0;
  double mrays_per_second() const { return seconds > 0.0 ? double(rays) * 1e-6 / seconds : 0.0; }
};

/// Traces the recorded rays of `set` (each thread's record split into chunks over TBB, chunks
/// keeping their order) on `threads` threads (0 = all).
ReplayResult replay_rays(const EmbreeAccel& accel, const std::vector<RayRecorder>& records, ReplaySet set, int threads);

}  // namespace lancer
