// Ray replay for `lancer bench --trace-only`: the same queries as the render, through the same
// EmbreeAccel calls, with no shading.
#include "lancer/accel/ray_replay.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>

namespace lancer {
namespace {

constexpr size_t chunk_rays = 4096;

bool in_set(const RecordedRay& r, ReplaySet set) {
  switch (set) {
    case ReplaySet::Camera:
    case ReplaySet::CameraPacket: return r.camera;
    case ReplaySet::Shadow:
    case ReplaySet::ShadowPacket: return r.shadow;
    default: return true;
  }
}

uint64_t trace_one(const EmbreeAccel& accel, const RecordedRay& r) {
  if (r.shadow) return accel.occluded(r.ray) ? 1 : 0;
  RawHit hit;
  return accel.intersect(r.ray, hit) ? 1 : 0;
}

/// Up to 16 rays of one kind as one packet.
uint64_t trace_packet(const EmbreeAccel& accel, const RecordedRay* const* rays, int n, bool shadow) {
  Ray packet[16];
  bool hit[16];
  for (int i = 0; i < n; ++i) packet[i] = rays[i]->ray;
  if (shadow) {
    accel.occluded16(packet, n, hit);
  } else {
    RawHit hits[16];
    accel.intersect16(packet, n, hits, hit);
  }
  return uint64_t(std::count(hit, hit + n, true));
}

}  // namespace

const char* replay_set_name(ReplaySet set) {
  switch (set) {
    case ReplaySet::Camera: return "camera";
    case ReplaySet::CameraPacket: return "camera-packet16";
    case ReplaySet::Shadow: return "shadow";
    case ReplaySet::ShadowPacket: return "shadow-packet16";
    default: return "all";
  }
}

ReplayResult replay_rays(const EmbreeAccel& accel, const std::vector<RayRecorder>& records, ReplaySet set, int threads) {
  // chunks of each thread's record keep their order; the subset's rays are gathered before the
  // clock starts, so only the queries are timed
  std::vector<std::vector<const RecordedRay*>> chunks;
  ReplayResult result;
  for (const RayRecorder& rec : records) {
    for (size_t begin = 0; begin < rec.rays.size(); begin += chunk_rays) {
      std::vector<const RecordedRay*> chunk;
      for (size_t i = begin; i < std::min(begin + chunk_rays, rec.rays.size()); ++i)
        if (in_set(rec.rays[i], set)) chunk.push_back(&rec.rays[i]);
      result.rays += chunk.size();
      chunks.push_back(std::move(chunk));
    }
  }
  const bool packets = set == ReplaySet::CameraPacket || set == ReplaySet::ShadowPacket;
  std::atomic<uint64_t> hits{0};
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  const auto start = std::chrono::steady_clock::now();
  arena.execute([&] {
    tbb::parallel_for(size_t(0), chunks.size(), [&](size_t c) {
      const std::vector<const RecordedRay*>& rays = chunks[c];
      uint64_t h = 0;
      if (packets) {
        for (size_t i = 0; i < rays.size(); i += 16) {
          h += trace_packet(accel, rays.data() + i, int(std::min<size_t>(16, rays.size() - i)), set == ReplaySet::ShadowPacket);
        }
      } else {
        for (const RecordedRay* r : rays) h += trace_one(accel, *r);
      }
      hits += h;
    });
  });
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.hits = hits;
  return result;
}

}  // namespace lancer
