// Recording the rays a render traces, so `lancer bench --trace-only` can replay exactly the same
// queries through Embree without shading (the traversal ceiling for that ray mix).
#pragma once

#include "lancer/core/ray.h"

#include <cstdint>
#include <vector>

namespace lancer {

/// One traced ray as Embree saw it: closest-hit or any-hit (occlusion) query.
struct RecordedRay {
  Ray ray;
  bool shadow = false;   // rtcOccluded1 (true) or rtcIntersect1 (false)
  bool camera = false;   // a camera ray's closest-hit query (traced in a 16-ray packet: the renderer's default)
};

/// Rays in the order one thread traced them (tiles keep their coherence), appended by the
/// renderer's recording integrator (render/whitted_integrator.h, RecordingRayTap).
struct RayRecorder {
  std::vector<RecordedRay> rays;
};

}  // namespace lancer
