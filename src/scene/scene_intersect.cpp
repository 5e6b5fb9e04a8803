// Scene::intersect(): turns Embree's raw hit into a SurfaceInteraction with a bounded-error point.
#include "lancer/core/float_bits.h"
#include "lancer/scene/scene.h"

#include "scene/compiled_scene.h"

#include <algorithm>
#include <optional>

namespace lancer {
namespace {

Vec3 normalize_or(const Vec3& v, const Vec3& fallback) {
  const float len2 = glm::dot(v, v);
  return len2 > 0.0f && std::isfinite(len2) ? v / std::sqrt(len2) : fallback;
}

/// Vertex i of a moving mesh at ray time t (linear between its motion steps, as Embree).
Vec3 moving_vertex(const CompiledMesh& mesh, uint32_t i, float t) {
  const float u = std::clamp(t, 0.0f, 1.0f) * float(mesh.motion_steps.size() - 1);
  const size_t k = std::min(size_t(u), mesh.motion_steps.size() - 2);
  const float f = u - float(k);
  return (1.0f - f) * mesh.motion_steps[k][i] + f * mesh.motion_steps[k + 1][i];
}

/// Vertex i of a mesh at ray time t; the static case stays inline in the hit's path.
inline Vec3 vertex_at(const CompiledMesh& mesh, uint32_t i, float t) {
  return mesh.motion_steps.empty() ? mesh.positions[i] : moving_vertex(mesh, i, t);
}

/// Point and error bound on a triangle from barycentrics (pbrt-v3, section 3.9.4).
void triangle_point(const CompiledMesh& mesh, uint32_t prim, float u, float v, float time, SurfaceInteraction& si) {
  const uint32_t i0 = mesh.indices[3 * prim], i1 = mesh.indices[3 * prim + 1], i2 = mesh.indices[3 * prim + 2];
  const Vec3 p0 = vertex_at(mesh, i0, time), p1 = vertex_at(mesh, i1, time), p2 = vertex_at(mesh, i2, time);
  const float b0 = 1.0f - u - v;
  si.p = b0 * p0 + u * p1 + v * p2;
  si.p_error = gamma_bound(7) * (glm::abs(b0 * p0) + glm::abs(u * p1) + glm::abs(v * p2));
  const Vec3 ng = glm::cross(p1 - p0, p2 - p0);
  si.ng = normalize_or(ng, Vec3(0.0f, 0.0f, 1.0f));
  si.ns = si.ng;
  si.p_shadow = si.p;
  if (!mesh.normals.empty()) {
    const Vec3 n = b0 * mesh.normals[i0] + u * mesh.normals[i1] + v * mesh.normals[i2];
    si.ns = normalize_or(n, si.ng);
    // the front is the side of the vertex normals, whatever the winding (pbrt-v4 and Mitsuba 3
    // decide it so): a mesh whose winding disagrees with its normals is not inside out
    if (glm::dot(si.ns, si.ng) < 0.0f) si.ng = -si.ng;
    // Hanika, "Hacking the Shadow Terminator" (Ray Tracing Gems II, 2021): lift p onto the
    // tangent planes of the vertex normals it lies below, blended by the barycentrics
    Vec3 lift(0.0f);
    const float b[3] = {b0, u, v};
    const Vec3* pv[3] = {&p0, &p1, &p2};
    const uint32_t iv[3] = {i0, i1, i2};
    for (int k = 0; k < 3; ++k) {
      const Vec3 nk = normalize_or(mesh.normals[iv[k]], si.ng);
      lift -= b[k] * std::min(0.0f, glm::dot(si.p - *pv[k], nk)) * nk;
    }
    si.p_shadow = si.p + lift;
  }
  if (!mesh.uvs.empty()) si.uv = b0 * mesh.uvs[i0] + u * mesh.uvs[i1] + v * mesh.uvs[i2];
  if (!mesh.uvs1.empty()) si.uv1 = b0 * mesh.uvs1[i0] + u * mesh.uvs1[i1] + v * mesh.uvs1[i2];
  if (!mesh.colors.empty()) si.color = b0 * mesh.colors[i0] + u * mesh.colors[i1] + v * mesh.colors[i2];
  if (!mesh.tangents.empty()) {
    const Vec3 t = b0 * Vec3(mesh.tangents[i0]) + u * Vec3(mesh.tangents[i1]) + v * Vec3(mesh.tangents[i2]);
    si.tangent = Vec4(t, mesh.tangents[i0].w < 0.0f ? -1.0f : 1.0f);
  }
}

/// Point on a sphere, reprojected onto its surface (pbrt-v3, section 3.9.4).
void sphere_point(const AccelSphere& s, const Vec3& p_approx, bool needs_uv, SurfaceInteraction& si) {
  const Vec3 n = normalize_or(p_approx - s.center, Vec3(0.0f, 0.0f, 1.0f));
  const Vec3 offset = s.radius * n;
  si.p = s.center + offset;
  si.p_error = gamma_bound(5) * glm::abs(offset) + gamma_bound(2) * glm::abs(si.p);
  si.ng = n;
  si.ns = n;
  si.p_shadow = si.p;
  if (needs_uv) si.uv = sphere_uv(n);
}

/// Point on a disk, projected onto its plane.
void disk_point(const AccelDisk& d, const Vec3& p_approx, bool needs_uv, SurfaceInteraction& si) {
  const Vec3 r = p_approx - d.center;
  const Vec3 in_plane = r - glm::dot(r, d.normal) * d.normal;
  si.p = d.center + in_plane;
  si.p_error = gamma_bound(6) * (glm::abs(d.center) + glm::abs(in_plane) + Vec3(d.radius * 1e-7f));
  si.ng = d.normal;
  si.ns = d.normal;
  si.p_shadow = si.p;
  if (!needs_uv) return;
  Vec3 t, b;
  orthonormal_basis(d.normal, t, b);
  si.uv = disk_uv(in_plane, t, b, d.radius);
}

/// Moves an object-space interaction to render space, growing the error bound (pbrt-v3 2.8.5).
void to_render_space(const Placement& o, SurfaceInteraction& si) {
  const Mat4& m = o.render_from_object;
  const Mat3 abs_m(glm::abs(Vec3(m[0])), glm::abs(Vec3(m[1])), glm::abs(Vec3(m[2])));
  const Vec3 p = Vec3(m * Vec4(si.p, 1.0f));
  si.p_error = (gamma_bound(3) + 1.0f) * (abs_m * si.p_error) +
               gamma_bound(3) * (abs_m * glm::abs(si.p) + glm::abs(Vec3(m[3])));
  si.p = p;
  si.p_shadow = Vec3(m * Vec4(si.p_shadow, 1.0f));
  si.ng = normalize_or(o.normal_from_object * si.ng, si.ng);
  si.ns = normalize_or(o.normal_from_object * si.ns, si.ng);
  // a mirroring placement flips the bitangent: B' = M B = sign(det M) w cross(N', T')
  if (si.tangent.w != 0.0f) {
    const Mat3 lin(m);
    si.tangent = Vec4(lin * Vec3(si.tangent), glm::determinant(lin) < 0.0f ? -si.tangent.w : si.tangent.w);
  }
}

}  // namespace

bool Scene::intersect(const Ray& ray, SurfaceInteraction& si) const {
  RawHit hit;
  if (!m_compiled->accel.intersect(ray, hit)) return false;
  interaction(ray, hit, si);
  return true;
}

void Scene::interaction(const Ray& ray, const RawHit& hit, SurfaceInteraction& si) const {
  const CompiledObject& object = m_compiled->objects[hit.object];
  const Placement* place = &object.placement;
  std::optional<Placement> at_time;  // constructed only for a moving instance (most hits are not)
  if (!object.motion.empty()) {
    // a moving instance: its transform at this ray's time
    at_time.emplace();
    at_time->render_from_object = motion_transform(object.motion, ray.time);
    at_time->object_from_render = glm::inverse(at_time->render_from_object);
    at_time->normal_from_object = glm::transpose(glm::inverse(Mat3(at_time->render_from_object)));
    place = &*at_time;
  }
  si.time = ray.time;
  si.t = hit.t;
  si.material = object.material;
  si.object = hit.object;
  si.primitive = hit.primitive;
  if (object.kind == GeometryKind::Mesh) {
    triangle_point(m_compiled->meshes[object.geometry], hit.primitive, hit.u, hit.v, ray.time, si);
  } else {
    Vec3 p = ray.at(hit.t);
    if (object.instanced) p = Vec3(place->object_from_render * Vec4(p, 1.0f));
    if (object.kind == GeometryKind::Sphere) sphere_point(m_compiled->spheres[object.geometry], p, object.needs_uv, si);
    else disk_point(m_compiled->disks[object.geometry], p, object.needs_uv, si);
  }
  if (object.instanced) to_render_space(*place, si);
}

}  // namespace lancer
