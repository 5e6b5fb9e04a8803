// Ray replay for `lancer bench --trace-only`: the same queries as the render, no shading.
#include "lancer/accel/ray_replay.h"

#include <embree3/rtcore.h>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <limits>

namespace lancer {
namespace {

constexpr size_t chunk_rays = 4096;

struct Chunk {
  const RecordedRay* begin;
  size_t count;
};

bool in_set(const RecordedRay& r, ReplaySet set) {
  switch (set) {
    case ReplaySet::Camera:
    case ReplaySet::CameraPacket: return r.camera;
    case ReplaySet::Shadow:
    case ReplaySet::ShadowPacket: return r.shadow;
    default: return true;
  }
}

void fill(RTCRay& out, const Ray& r, bool shadow) {
  out.org_x = r.o.x, out.org_y = r.o.y, out.org_z = r.o.z;
  out.tnear = shadow ? 0.0f : r.tmin;
  out.dir_x = r.d.x, out.dir_y = r.d.y, out.dir_z = r.d.z;
  out.time = r.time;
  out.tfar = r.tmax;
  out.mask = ~0u;
  out.id = 0;
  out.flags = 0;
}

uint64_t trace_one(RTCScene scene, const RecordedRay& r) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  if (r.shadow) {
    RTCRay ray;
    fill(ray, r.ray, true);
    rtcOccluded1(scene, &context, &ray);
    return ray.tfar == -std::numeric_limits<float>::infinity() ? 1 : 0;
  }
  RTCRayHit rh;
  fill(rh.ray, r.ray, false);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &context, &rh);
  return rh.hit.geomID != RTC_INVALID_GEOMETRY_ID ? 1 : 0;
}

/// Up to 16 rays of one kind as one packet.
uint64_t trace_packet(RTCScene scene, const RecordedRay* const* rays, int n, bool shadow) {
  alignas(64) int valid[16];
  alignas(64) RTCRayHit16 rh;
  for (int i = 0; i < 16; ++i) {
    valid[i] = i < n ? -1 : 0;
    const Ray& r = rays[i < n ? i : 0]->ray;
    rh.ray.org_x[i] = r.o.x, rh.ray.org_y[i] = r.o.y, rh.ray.org_z[i] = r.o.z;
    rh.ray.tnear[i] = shadow ? 0.0f : r.tmin;
    rh.ray.dir_x[i] = r.d.x, rh.ray.dir_y[i] = r.d.y, rh.ray.dir_z[i] = r.d.z;
    rh.ray.time[i] = r.time;
    rh.ray.tfar[i] = r.tmax;
    rh.ray.mask[i] = ~0u;
    rh.ray.id[i] = unsigned(i);
    rh.ray.flags[i] = 0;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  if (!shadow) context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  uint64_t hits = 0;
  if (shadow) {
    rtcOccluded16(valid, scene, &context, &rh.ray);
    for (int i = 0; i < n; ++i) hits += rh.ray.tfar[i] == -std::numeric_limits<float>::infinity() ? 1 : 0;
  } else {
    rtcIntersect16(valid, scene, &context, &rh);
    for (int i = 0; i < n; ++i) hits += rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID ? 1 : 0;
  }
  return hits;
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
  RTCScene scene = static_cast<RTCScene>(const_cast<void*>(accel.native_scene()));
  std::vector<Chunk> chunks;
  ReplayResult result;
  for (const RayRecorder& rec : records) {
    for (size_t i = 0; i < rec.rays.size(); i += chunk_rays) chunks.push_back({rec.rays.data() + i, std::min(chunk_rays, rec.rays.size() - i)});
    for (const RecordedRay& r : rec.rays) result.rays += in_set(r, set) ? 1 : 0;
  }
  const bool packets = set == ReplaySet::CameraPacket || set == ReplaySet::ShadowPacket;
  std::atomic<uint64_t> hits{0};
  // the subset's rays are gathered before the clock starts: only traversal is timed
  std::vector<std::vector<const RecordedRay*>> selected(chunks.size());
  for (size_t c = 0; c < chunks.size(); ++c) {
    for (size_t i = 0; i < chunks[c].count; ++i)
      if (in_set(chunks[c].begin[i], set)) selected[c].push_back(chunks[c].begin + i);
  }
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  const auto start = std::chrono::steady_clock::now();
  arena.execute([&] {
    tbb::parallel_for(size_t(0), chunks.size(), [&](size_t c) {
      const std::vector<const RecordedRay*>& rays = selected[c];
      uint64_t h = 0;
      if (packets) {
        for (size_t i = 0; i < rays.size(); i += 16) h += trace_packet(scene, rays.data() + i, int(std::min<size_t>(16, rays.size() - i)), set == ReplaySet::ShadowPacket);
      } else {
        for (const RecordedRay* r : rays) h += trace_one(scene, *r);
      }
      hits += h;
    });
  });
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.hits = hits;
  return result;
}

}  // namespace lancer
