// All Embree calls live here: device, scenes, triangle/sphere/instance geometry, ray queries.
#include "lancer/accel/embree_accel.h"

#include "accel/analytic_shapes.h"

#include <embree3/rtcore.h>

#include "lancer/core/hash.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace lancer {
namespace {

// Embree reports errors through this callback (C code: no exception may cross it); the message
// is kept and raised by the next commit.
void embree_error(void* user, RTCError code, const char* message) {
  if (code == RTC_ERROR_NONE) return;
  auto* last = static_cast<std::string*>(user);
  if (last->empty()) {
    *last = "Embree error " + std::to_string(int(code)) + ": " + (message ? message : "unknown");
  }
}

RTCBuildQuality to_rtc(AccelOptions::Quality q) {
  switch (q) {
    case AccelOptions::Quality::Low: return RTC_BUILD_QUALITY_LOW;
    case AccelOptions::Quality::High: return RTC_BUILD_QUALITY_HIGH;
    default: return RTC_BUILD_QUALITY_MEDIUM;
  }
}

uint32_t float_bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

// rejects hits the mesh's filter does not accept
void hit_filter(const RTCFilterFunctionNArguments* args) {
  const auto* test = static_cast<const HitFilter*>(args->geometryUserPtr);
  const unsigned n = args->N;
  for (unsigned i = 0; i < n; ++i) {
    if (args->valid[i] != -1) continue;
    uint32_t h = hash_u32(float_bits(RTCRayN_org_x(args->ray, n, i)));
    h = hash_combine(h, float_bits(RTCRayN_org_y(args->ray, n, i)));
    h = hash_combine(h, float_bits(RTCRayN_org_z(args->ray, n, i)));
    h = hash_combine(h, float_bits(RTCRayN_dir_x(args->ray, n, i)));
    h = hash_combine(h, float_bits(RTCRayN_dir_y(args->ray, n, i)));
    const uint32_t prim = RTCHitN_primID(args->hit, n, i);
    const Vec3 dir(RTCRayN_dir_x(args->ray, n, i), RTCRayN_dir_y(args->ray, n, i), RTCRayN_dir_z(args->ray, n, i));
    if (!test->accept(test->user, prim, RTCHitN_u(args->hit, n, i), RTCHitN_v(args->hit, n, i), dir, hash_combine(h, prim))) {
      args->valid[i] = 0;
    }
  }
}

// counts the bytes Embree holds (BVHs, build scratch) for the memory-per-triangle figures
bool memory_monitor(void* user, ssize_t bytes, bool /*post*/) {
  static_cast<std::atomic<int64_t>*>(user)->fetch_add(int64_t(bytes), std::memory_order_relaxed);
  return true;
}

}  // namespace

struct EmbreeAccel::Impl {
  AccelOptions options;
  std::atomic<int64_t> bytes{0};
  int64_t peak_bytes = 0;
  double build_seconds = 0.0;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<RTCScene> prototypes;
  std::string error;

  void raise_error() {
    if (!error.empty()) throw std::runtime_error(error);
  }

  RTCScene new_scene() {
    RTCScene s = rtcNewScene(device);
    int flags = RTC_SCENE_FLAG_NONE;
    if (options.robust) flags |= RTC_SCENE_FLAG_ROBUST;
    if (options.compact) flags |= RTC_SCENE_FLAG_COMPACT;
    rtcSetSceneFlags(s, RTCSceneFlags(flags));
    rtcSetSceneBuildQuality(s, to_rtc(options.quality));
    return s;
  }

  RTCGeometry mesh_geometry(const AccelMesh& mesh) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    if (mesh.motion_steps.size() > 1) {
      rtcSetGeometryTimeStepCount(g, unsigned(mesh.motion_steps.size()));
      for (unsigned i = 0; i < mesh.motion_steps.size(); ++i) {
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, i, RTC_FORMAT_FLOAT3, mesh.motion_steps[i], 0, sizeof(Vec3),
                                   mesh.vertex_count);
      }
    } else {
      rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, mesh.positions, 0, sizeof(Vec3),
                                 mesh.vertex_count);
    }
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, mesh.indices, 0,
                               3 * sizeof(uint32_t), mesh.triangle_count);
    rtcSetGeometryBuildQuality(g, to_rtc(options.quality));
    if (mesh.filter) {
      rtcSetGeometryUserData(g, const_cast<HitFilter*>(mesh.filter));
      rtcSetGeometryIntersectFilterFunction(g, hit_filter);
      rtcSetGeometryOccludedFilterFunction(g, hit_filter);
    }
    rtcCommitGeometry(g);
    return g;
  }

  void attach(RTCScene s, RTCGeometry g, uint32_t id) {
    rtcAttachGeometryByID(s, g, id);
    rtcReleaseGeometry(g);
  }

  uint32_t add_prototype(RTCGeometry g) {
    RTCScene s = new_scene();
    attach(s, g, 0);
    const auto start = std::chrono::steady_clock::now();
    rtcCommitScene(s);
    build_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    prototypes.push_back(s);
    return uint32_t(prototypes.size() - 1);
  }
};

EmbreeAccel::EmbreeAccel(const AccelOptions& options) : m_impl(std::make_unique<Impl>()) {
  m_impl->options = options;
  const std::string config = options.threads > 0 ? "threads=" + std::to_string(options.threads) : "";
  m_impl->device = rtcNewDevice(config.c_str());
  if (!m_impl->device) throw std::runtime_error("cannot create the Embree device");
  rtcSetDeviceErrorFunction(m_impl->device, embree_error, &m_impl->error);
  rtcSetDeviceMemoryMonitorFunction(m_impl->device, memory_monitor, &m_impl->bytes);
  m_impl->scene = m_impl->new_scene();
}

EmbreeAccel::~EmbreeAccel() {
  if (m_impl->scene) rtcReleaseScene(m_impl->scene);
  for (RTCScene s : m_impl->prototypes) rtcReleaseScene(s);
  if (m_impl->device) rtcReleaseDevice(m_impl->device);
}

void EmbreeAccel::add_mesh(uint32_t object, const AccelMesh& mesh) {
  m_impl->attach(m_impl->scene, m_impl->mesh_geometry(mesh), object);
}

void EmbreeAccel::add_sphere(uint32_t object, const AccelSphere* sphere) {
  m_impl->attach(m_impl->scene, new_sphere_geometry(m_impl->device, sphere), object);
}

void EmbreeAccel::add_disk(uint32_t object, const AccelDisk* disk) {
  m_impl->attach(m_impl->scene, new_disk_geometry(m_impl->device, disk), object);
}

uint32_t EmbreeAccel::add_disk_prototype(const AccelDisk* disk) {
  return m_impl->add_prototype(new_disk_geometry(m_impl->device, disk));
}

uint32_t EmbreeAccel::add_mesh_prototype(const AccelMesh& mesh) {
  return m_impl->add_prototype(m_impl->mesh_geometry(mesh));
}

uint32_t EmbreeAccel::add_sphere_prototype(const AccelSphere* sphere) {
  return m_impl->add_prototype(new_sphere_geometry(m_impl->device, sphere));
}

void EmbreeAccel::add_instance(uint32_t object, uint32_t prototype, const float* render_from_object) {
  RTCGeometry g = rtcNewGeometry(m_impl->device, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(g, m_impl->prototypes.at(prototype));
  rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, render_from_object);
  rtcCommitGeometry(g);
  m_impl->attach(m_impl->scene, g, object);
}

void EmbreeAccel::add_motion_instance(uint32_t object, uint32_t prototype, const std::vector<InstanceStep>& steps) {
  RTCGeometry g = rtcNewGeometry(m_impl->device, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(g, m_impl->prototypes.at(prototype));
  rtcSetGeometryTimeStepCount(g, unsigned(steps.size()));
  for (unsigned i = 0; i < steps.size(); ++i) {
    RTCQuaternionDecomposition q;
    rtcInitQuaternionDecomposition(&q);
    rtcQuaternionDecompositionSetScale(&q, steps[i].scale.x, steps[i].scale.y, steps[i].scale.z);
    rtcQuaternionDecompositionSetQuaternion(&q, steps[i].rotation.w, steps[i].rotation.x, steps[i].rotation.y, steps[i].rotation.z);
    rtcQuaternionDecompositionSetTranslation(&q, steps[i].translation.x, steps[i].translation.y, steps[i].translation.z);
    rtcSetGeometryTransformQuaternion(g, i, &q);
  }
  rtcCommitGeometry(g);
  m_impl->attach(m_impl->scene, g, object);
}

void EmbreeAccel::commit() {
  m_impl->raise_error();
  const auto start = std::chrono::steady_clock::now();
  rtcCommitScene(m_impl->scene);
  m_impl->build_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m_impl->raise_error();
}

size_t EmbreeAccel::memory_bytes() const { return size_t(std::max<int64_t>(0, m_impl->bytes.load())); }
double EmbreeAccel::build_seconds() const { return m_impl->build_seconds; }


namespace {

void fill_ray(RTCRay& r, const Ray& ray, float tnear) {
  r.org_x = ray.o.x, r.org_y = ray.o.y, r.org_z = ray.o.z;
  r.tnear = tnear;
  r.dir_x = ray.d.x, r.dir_y = ray.d.y, r.dir_z = ray.d.z;
  r.time = ray.time;
  r.tfar = ray.tmax;
  r.mask = ~0u;
  r.id = 0;
  r.flags = 0;
}

/// Lanes [0, n) of a packet from rays; the others are invalid (copies of ray 0).
void fill_ray16(RTCRay16& r, int* valid, const Ray* rays, int n, bool shadow) {
  for (int i = 0; i < 16; ++i) {
    valid[i] = i < n ? -1 : 0;
    const Ray& ray = rays[i < n ? i : 0];
    r.org_x[i] = ray.o.x, r.org_y[i] = ray.o.y, r.org_z[i] = ray.o.z;
    r.tnear[i] = shadow ? 0.0f : ray.tmin;
    r.dir_x[i] = ray.d.x, r.dir_y[i] = ray.d.y, r.dir_z[i] = ray.d.z;
    r.time[i] = ray.time;
    r.tfar[i] = ray.tmax;
    r.mask[i] = ~0u;
    r.id[i] = unsigned(i);
    r.flags[i] = 0;
  }
}

constexpr float blocked_tfar = -std::numeric_limits<float>::infinity();  // what rtcOccluded* leaves in tfar

}  // namespace

bool EmbreeAccel::intersect(const Ray& ray, RawHit& hit) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  fill_ray(rh.ray, ray, ray.tmin);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(m_impl->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  hit.t = rh.ray.tfar;
  hit.u = rh.hit.u;
  hit.v = rh.hit.v;
  hit.object = rh.hit.instID[0] != RTC_INVALID_GEOMETRY_ID ? rh.hit.instID[0] : rh.hit.geomID;
  hit.primitive = rh.hit.primID;
  return true;
}

void EmbreeAccel::intersect16(const Ray* rays, int n, RawHit* hits, bool* hit, bool coherent) const {
  alignas(64) int valid[16];
  alignas(64) RTCRayHit16 rh;
  fill_ray16(rh.ray, valid, rays, n, false);
  for (int i = 0; i < 16; ++i) {
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  rtcIntersect16(valid, m_impl->scene, &context, &rh);
  for (int i = 0; i < n; ++i) {
    hit[i] = rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    if (!hit[i]) continue;
    hits[i].t = rh.ray.tfar[i];
    hits[i].u = rh.hit.u[i];
    hits[i].v = rh.hit.v[i];
    hits[i].object = rh.hit.instID[0][i] != RTC_INVALID_GEOMETRY_ID ? rh.hit.instID[0][i] : rh.hit.geomID[i];
    hits[i].primitive = rh.hit.primID[i];
  }
}

bool EmbreeAccel::occluded(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r;
  fill_ray(r, ray, 0.0f);
  rtcOccluded1(m_impl->scene, &context, &r);
  return r.tfar == blocked_tfar;
}

void EmbreeAccel::occluded16(const Ray* rays, int n, bool* blocked) const {
  alignas(64) int valid[16];
  alignas(64) RTCRay16 r;
  fill_ray16(r, valid, rays, n, true);
  // no RTC_INTERSECT_CONTEXT_FLAG_COHERENT: with it Embree 3.13.5 never returns on the knot scene
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcOccluded16(valid, m_impl->scene, &context, &r);
  for (int i = 0; i < n; ++i) blocked[i] = r.tfar[i] == blocked_tfar;
}

}  // namespace lancer
