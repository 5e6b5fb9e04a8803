// Analytic spheres and disks as Embree user geometry: bounds, robust roots, intersect and
// occlusion callbacks.
#include "accel/analytic_shapes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace lancer {
namespace {

void sphere_bounds(const RTCBoundsFunctionArguments* args) {
  const auto* s = static_cast<const AccelSphere*>(args->geometryUserPtr);
  RTCBounds* b = args->bounds_o;
  // pad by a few ulps so the BVH never clips a hit found by the quadratic
  const float r = s->radius * (1.0f + 1e-6f);
  b->lower_x = s->center.x - r;
  b->lower_y = s->center.y - r;
  b->lower_z = s->center.z - r;
  b->upper_x = s->center.x + r;
  b->upper_y = s->center.y + r;
  b->upper_z = s->center.z + r;
}

/// Nearest root of |o + t d - c| = r inside (tnear, tfar), or -1. Uses the stable form of
/// Haines et al. (Ray Tracing Gems, ch. 7) and rejects roots within the error bound of t = 0, so
/// a ray leaving the sphere's surface does not hit it again.
float root(const AccelSphere& s, const Vec3& o, const Vec3& d, float tnear, float tfar) {
  const Vec3 f = o - s.center;
  const float a = glm::dot(d, d);
  const float b = glm::dot(f, d);  // half of the usual b
  const Vec3 l = f - (b / a) * d;
  const float disc = a * (s.radius * s.radius - glm::dot(l, l));
  if (disc < 0.0f) return -1.0f;
  const float c = glm::dot(f, f) - s.radius * s.radius;
  const float q = -(b + std::copysign(std::sqrt(disc), b));
  float t0 = q != 0.0f ? c / q : 0.0f;
  float t1 = q / a;
  if (t0 > t1) std::swap(t0, t1);
  const float t_error = 16.0f * std::numeric_limits<float>::epsilon() *
                        (glm::length(f) + s.radius) / std::sqrt(a);
  const float lo = std::max(tnear, t_error);
  if (t0 > lo && t0 < tfar) return t0;
  if (t1 > lo && t1 < tfar) return t1;
  return -1.0f;
}

void disk_bounds(const RTCBoundsFunctionArguments* args) {
  const auto* d = static_cast<const AccelDisk*>(args->geometryUserPtr);
  // per axis, the disk extends r * sqrt(1 - n_i^2) from its centre
  const Vec3 ext = d->radius * (1.0f + 1e-6f) * glm::sqrt(glm::max(Vec3(0.0f), Vec3(1.0f) - d->normal * d->normal)) + Vec3(1e-7f * d->radius);
  RTCBounds* b = args->bounds_o;
  b->lower_x = d->center.x - ext.x;
  b->lower_y = d->center.y - ext.y;
  b->lower_z = d->center.z - ext.z;
  b->upper_x = d->center.x + ext.x;
  b->upper_y = d->center.y + ext.y;
  b->upper_z = d->center.z + ext.z;
}

/// Ray parameter of the disk's plane within the disk, or -1; rejects t inside the error bound
/// of t = 0 (a ray leaving the disk).
float root(const AccelDisk& d, const Vec3& o, const Vec3& dir, float tnear, float tfar) {
  const float denom = glm::dot(d.normal, dir);
  if (denom == 0.0f) return -1.0f;
  const Vec3 f = d.center - o;
  const float t = glm::dot(d.normal, f) / denom;
  const float t_error = 8.0f * std::numeric_limits<float>::epsilon() * (glm::length(f) + d.radius) / glm::length(dir);
  if (!(t > std::max(tnear, t_error) && t < tfar)) return -1.0f;
  const Vec3 r = o + t * dir - d.center;
  return glm::dot(r, r) <= d.radius * d.radius ? t : -1.0f;
}

Vec3 normal_at(const AccelSphere& s, const Vec3& p) { return p - s.center; }
Vec3 normal_at(const AccelDisk& d, const Vec3&) { return d.normal; }

/// Embree callbacks of an analytic user geometry S, given root() and normal_at() for S.
template <typename S>
void user_intersect(const RTCIntersectFunctionNArguments* args) {
  const auto* shape = static_cast<const S*>(args->geometryUserPtr);
  const unsigned n = args->N;
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, n);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, n);
  for (unsigned i = 0; i < n; ++i) {
    if (args->valid[i] != -1) continue;
    const Vec3 o(RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i));
    const Vec3 d(RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i));
    const float t = root(*shape, o, d, RTCRayN_tnear(ray, n, i), RTCRayN_tfar(ray, n, i));
    if (t < 0.0f) continue;
    const Vec3 ng = normal_at(*shape, o + t * d);
    RTCRayN_tfar(ray, n, i) = t;
    RTCHitN_Ng_x(hit, n, i) = ng.x;
    RTCHitN_Ng_y(hit, n, i) = ng.y;
    RTCHitN_Ng_z(hit, n, i) = ng.z;
    RTCHitN_u(hit, n, i) = 0.0f;
    RTCHitN_v(hit, n, i) = 0.0f;
    RTCHitN_primID(hit, n, i) = args->primID;
    RTCHitN_geomID(hit, n, i) = args->geomID;
    RTCHitN_instID(hit, n, i, 0) = args->context->instID[0];
  }
}

template <typename S>
void user_occluded(const RTCOccludedFunctionNArguments* args) {
  const auto* shape = static_cast<const S*>(args->geometryUserPtr);
  const unsigned n = args->N;
  RTCRayN* ray = args->ray;
  for (unsigned i = 0; i < n; ++i) {
    if (args->valid[i] != -1) continue;
    const Vec3 o(RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i));
    const Vec3 d(RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i));
    if (root(*shape, o, d, RTCRayN_tnear(ray, n, i), RTCRayN_tfar(ray, n, i)) >= 0.0f) {
      RTCRayN_tfar(ray, n, i) = -std::numeric_limits<float>::infinity();
    }
  }
}

}  // namespace

RTCGeometry new_sphere_geometry(RTCDevice device, const AccelSphere* sphere) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(g, 1);
  rtcSetGeometryUserData(g, const_cast<AccelSphere*>(sphere));
  rtcSetGeometryBoundsFunction(g, sphere_bounds, nullptr);
  rtcSetGeometryIntersectFunction(g, user_intersect<AccelSphere>);
  rtcSetGeometryOccludedFunction(g, user_occluded<AccelSphere>);
  rtcCommitGeometry(g);
  return g;
}

RTCGeometry new_disk_geometry(RTCDevice device, const AccelDisk* disk) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(g, 1);
  rtcSetGeometryUserData(g, const_cast<AccelDisk*>(disk));
  rtcSetGeometryBoundsFunction(g, disk_bounds, nullptr);
  rtcSetGeometryIntersectFunction(g, user_intersect<AccelDisk>);
  rtcSetGeometryOccludedFunction(g, user_occluded<AccelDisk>);
  rtcCommitGeometry(g);
  return g;
}

}  // namespace lancer
