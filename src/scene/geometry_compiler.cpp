// The scene's geometry in render space: each shape baked into world-shifted vertices, placed as an
// instance of a shared prototype, or given motion steps, with its hit filter; GeometryCompiler
// adds one shape at a time to the compiled scene and its BVH.
#include "scene/geometry_compiler.h"

#include "lancer/core/hash.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace lancer {
namespace {

/// A transform with orthogonal columns of equal length keeps a sphere a sphere.
bool is_similarity(const DMat4& m, double& scale) {
  const DVec3 c0(m[0]), c1(m[1]), c2(m[2]);
  const double l0 = glm::length(c0), l1 = glm::length(c1), l2 = glm::length(c2);
  scale = l0;
  const double tol = 1e-9 * std::max({l0, l1, l2});
  return std::abs(l0 - l1) <= tol && std::abs(l0 - l2) <= tol &&
         std::abs(glm::dot(c0, c1)) <= tol * l0 && std::abs(glm::dot(c0, c2)) <= tol * l0 &&
         std::abs(glm::dot(c1, c2)) <= tol * l1 && l0 > 0.0;
}

std::vector<std::vector<Vec3>> padded_steps(const TriangleMesh& mesh, bool moving, const DMat4* m) {
  std::vector<std::vector<Vec3>> steps;
  if (!moving) return steps;
  for (const auto& step : mesh.motion_positions) {
    std::vector<Vec3> out;
    out.reserve(step.size() + 1);
    for (const Vec3& p : step) out.push_back(m ? Vec3(DVec3(*m * glm::dvec4(DVec3(p), 1.0))) : p);
    out.emplace_back(0.0f);
    steps.push_back(std::move(out));
  }
  return steps;
}

CompiledMesh object_space_mesh(const TriangleMesh& mesh, bool vertex_motion) {
  CompiledMesh out;
  out.positions = mesh.positions;
  out.positions.emplace_back(0.0f);
  out.motion_steps = padded_steps(mesh, vertex_motion, nullptr);
  out.normals = mesh.normals;
  out.uvs = mesh.uvs;
  out.uvs1 = mesh.uvs1;
  out.colors = mesh.colors;
  out.tangents = mesh.tangents;
  out.indices = mesh.indices;
  return out;
}

/// Applies m (double precision) to every vertex; reverses the winding when m mirrors, so the
/// front side stays the one the author meant.
CompiledMesh baked_mesh(const TriangleMesh& mesh, const DMat4& m, bool vertex_motion) {
  CompiledMesh out;
  out.motion_steps = padded_steps(mesh, vertex_motion, &m);
  out.positions.reserve(mesh.positions.size() + 1);
  for (const Vec3& p : mesh.positions) out.positions.emplace_back(DVec3(m * glm::dvec4(DVec3(p), 1.0)));
  out.positions.emplace_back(0.0f);
  const glm::dmat3 nm = glm::transpose(glm::inverse(glm::dmat3(m)));
  out.normals.reserve(mesh.normals.size());
  for (const Vec3& n : mesh.normals) {
    const DVec3 tn = nm * DVec3(n);
    const double len = glm::length(tn);
    out.normals.emplace_back(len > 0.0 ? Vec3(tn / len) : Vec3(0.0f));
  }
  out.uvs = mesh.uvs;
  out.uvs1 = mesh.uvs1;
  out.colors = mesh.colors;
  const glm::dmat3 lin(m);
  // a mirroring transform flips the bitangent sign: B' = M B = sign(det M) w cross(N', T')
  const float handedness = glm::determinant(lin) < 0.0 ? -1.0f : 1.0f;
  out.tangents.reserve(mesh.tangents.size());
  for (const Vec4& t : mesh.tangents) {
    const DVec3 tt = lin * DVec3(Vec3(t));
    const double len = glm::length(tt);
    out.tangents.emplace_back(len > 0.0 ? Vec3(tt / len) : Vec3(0.0f), handedness * t.w);
  }
  out.indices = mesh.indices;
  if (glm::determinant(glm::dmat3(m)) < 0.0) {
    for (size_t i = 0; i + 2 < out.indices.size(); i += 3) std::swap(out.indices[i + 1], out.indices[i + 2]);
  }
  return out;
}

AccelMesh accel_view(const CompiledMesh& m, const HitFilter* filter) {
  AccelMesh a{m.positions.data(), m.vertex_count(), m.indices.data(), m.indices.size() / 3, filter, {}};
  for (const auto& step : m.motion_steps) a.motion_steps.push_back(step.data());
  return a;
}

/// Rigid motion steps over the shutter: two when the keys are exactly the shutter's ends,
/// otherwise nine samples of the interpolated keys.
std::vector<InstanceStep> motion_steps(const Shape& shape, double open, double close, const DVec3& origin) {
  const auto& keys = shape.motion;
  const bool ends = keys.size() == 2 && keys[0].time == open && keys[1].time == close;
  const int n = ends ? 2 : 9;
  std::vector<InstanceStep> steps;
  for (int i = 0; i < n; ++i) {
    const TransformKey k = interpolate_keys(keys, open + (close - open) * double(i) / double(n - 1));
    const glm::dquat q = glm::normalize(k.rotation);
    steps.push_back({Vec3(k.scale), Vec4(float(q.x), float(q.y), float(q.z), float(q.w)), Vec3(k.translation - origin)});
  }
  return steps;
}

void set_motion(CompiledObject& object, std::vector<InstanceStep> steps) {
  object.instanced = true;
  object.motion = std::move(steps);
  object.placement.render_from_object = motion_transform(object.motion, 0.0f);
  object.placement.object_from_render = glm::inverse(object.placement.render_from_object);
  object.placement.normal_from_object = glm::transpose(glm::inverse(Mat3(object.placement.render_from_object)));
}

/// Whether a hit counts: a culled back face does not (front = the side of the vertex normals,
/// else of the winding, as Scene::interaction decides it); MASK keeps alpha >= cutoff, BLEND a
/// hash-chosen fraction alpha.
bool accept_hit(const void* user, uint32_t prim, float u, float v, const Vec3& dir, uint32_t ray_hash) {
  const auto& f = *static_cast<const SurfaceFilter*>(user);
  const uint32_t* idx = &f.mesh->indices[3 * size_t(prim)];
  if (f.cull_back) {
    const std::vector<Vec3>& p = f.mesh->positions;
    Vec3 front = glm::cross(p[idx[1]] - p[idx[0]], p[idx[2]] - p[idx[0]]);
    if (!f.mesh->normals.empty()) {
      const Vec3 ns = (1.0f - u - v) * f.mesh->normals[idx[0]] + u * f.mesh->normals[idx[1]] + v * f.mesh->normals[idx[2]];
      if (glm::dot(ns, front) < 0.0f) front = -front;
    }
    if (glm::dot(dir, front) > 0.0f) return false;
  }
  if (!f.alpha) return true;
  // the base colour slot's uvs (set and transform), and the vertex colour's alpha
  float alpha = f.material->alpha;
  const UvMapping& map = f.material->albedo_uv;
  const std::vector<Vec2>& uvs = map.set == 1 ? f.mesh->uvs1 : f.mesh->uvs;
  if (f.texture && !uvs.empty()) {
    const Vec2 uv = (1.0f - u - v) * uvs[idx[0]] + u * uvs[idx[1]] + v * uvs[idx[2]];
    alpha *= eval_texture(*f.texture, map.apply(uv)).a;
  }
  if (!f.mesh->colors.empty()) {
    alpha *= (1.0f - u - v) * f.mesh->colors[idx[0]].a + u * f.mesh->colors[idx[1]].a + v * f.mesh->colors[idx[2]].a;
  }
  if (f.material->alpha_mode == AlphaMode::Mask) return alpha >= f.material->alpha_cutoff;
  return unit_float(ray_hash) < alpha;
}

/// Filters hits on a material's back faces when it culls them (glTF doubleSided false on a
/// surface that lets no light through).
bool culls_back_faces(const Material& m) {
  const bool transmissive = m.kind == MaterialKind::Dielectric || (m.kind == MaterialKind::Pbr && m.transmission > 0.0f);
  return m.back_face == BackFace::Cull && !transmissive;
}

void set_instance_transform(CompiledObject& object, const DMat4& render_from_object) {
  object.instanced = true;
  object.placement.render_from_object = Mat4(render_from_object);
  object.placement.object_from_render = Mat4(glm::inverse(render_from_object));
  object.placement.normal_from_object = Mat3(glm::transpose(glm::inverse(glm::dmat3(render_from_object))));
}

void column_major_3x4(const Mat4& m, float out[12]) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) out[c * 3 + r] = m[c][r];
}

}  // namespace

GeometryCompiler::GeometryCompiler(const Scene& scene, Scene::Compiled& compiled)
    : m_scene(scene), m_c(compiled), m_uses(scene.meshes.size(), 0) {
  m_render_from_world = glm::translate(DMat4(1.0), -compiled.origin);
  m_shutter = scene.render.shutter_close > scene.render.shutter_open;
  for (const Shape& shape : scene.shapes)
    if (shape.kind == GeometryKind::Mesh) ++m_uses[shape.geometry];
}

bool GeometryCompiler::filtered(uint32_t material) const {
  const Material& mat = m_scene.materials[material];
  return mat.alpha_mode != AlphaMode::Opaque || culls_back_faces(mat);
}

const HitFilter* GeometryCompiler::hit_filter(const CompiledMesh& mesh, uint32_t material) {
  if (!filtered(material)) return nullptr;
  const Material& mat = m_scene.materials[material];
  SurfaceFilter& f = m_c.filters.emplace_back();
  f.mesh = &mesh;
  f.material = &mat;
  f.texture = mat.albedo_texture >= 0 ? &m_scene.textures[size_t(mat.albedo_texture)] : nullptr;
  f.alpha = mat.alpha_mode != AlphaMode::Opaque;
  f.cull_back = culls_back_faces(mat);
  f.filter = {accept_hit, &f};
  return &f.filter;
}

void GeometryCompiler::add(const Shape& shape) {
  const uint32_t id = uint32_t(m_c.objects.size());
  CompiledObject object;
  object.kind = shape.kind;
  object.material = shape.material;
  const Material& mat = m_scene.materials[shape.material];
  object.needs_uv = mat.albedo_texture >= 0 || mat.metallic_roughness_texture >= 0 || mat.normal_texture >= 0 ||
                    mat.emission_texture >= 0 || mat.transmission_texture >= 0;
  const DMat4 m = m_render_from_world * shape.world_at(m_scene.render.shutter_open);
  if (m_shutter && shape.motion.size() >= 2) add_moving(id, shape, object);
  else if (shape.kind == GeometryKind::Mesh) add_mesh(id, shape, m, object);
  else if (shape.kind == GeometryKind::Sphere) add_sphere(id, shape, m, object);
  else add_disk(id, shape, m, object);
  m_c.objects.push_back(object);
}

void GeometryCompiler::add_moving(uint32_t id, const Shape& shape, CompiledObject& object) {
  // a moving shape is its own prototype, placed by an instance with motion steps
  m_c.motion = true;
  uint32_t prototype = 0;
  object.geometry = uint32_t(shape.kind == GeometryKind::Mesh     ? m_c.meshes.size()
                             : shape.kind == GeometryKind::Sphere ? m_c.spheres.size()
                                                                  : m_c.disks.size());
  if (shape.kind == GeometryKind::Mesh) {
    const TriangleMesh& mesh = m_scene.meshes[shape.geometry];
    m_c.meshes.push_back(object_space_mesh(mesh, mesh.motion_positions.size() >= 2));
    prototype = m_c.accel.add_mesh_prototype(accel_view(m_c.meshes.back(), hit_filter(m_c.meshes.back(), shape.material)));
  } else if (shape.kind == GeometryKind::Sphere) {
    const Sphere& sphere = m_scene.spheres[shape.geometry];
    m_c.spheres.push_back({Vec3(sphere.center), float(sphere.radius)});
    prototype = m_c.accel.add_sphere_prototype(&m_c.spheres.back());
  } else {
    const Disk& disk = m_scene.disks[shape.geometry];
    m_c.disks.push_back({Vec3(disk.center), Vec3(glm::normalize(disk.normal)), float(disk.radius)});
    prototype = m_c.accel.add_disk_prototype(&m_c.disks.back());
  }
  set_motion(object, motion_steps(shape, m_scene.render.shutter_open, m_scene.render.shutter_close, m_c.origin));
  m_c.accel.add_motion_instance(id, prototype, object.motion);
}

void GeometryCompiler::add_mesh(uint32_t id, const Shape& shape, const DMat4& m, CompiledObject& object) {
  const TriangleMesh& mesh = m_scene.meshes[shape.geometry];
  const bool vertex_motion = m_shutter && mesh.motion_positions.size() >= 2;
  m_c.motion |= vertex_motion;
  if (m_uses[shape.geometry] == 1) {
    object.geometry = uint32_t(m_c.meshes.size());
    m_c.meshes.push_back(baked_mesh(mesh, m, vertex_motion));
    m_c.accel.add_mesh(id, accel_view(m_c.meshes.back(), hit_filter(m_c.meshes.back(), shape.material)));
    return;
  }
  // prototypes per (mesh, filtered material or -1): coverage and culling belong to the geometry
  const int filter_key = filtered(shape.material) ? int(shape.material) : -1;
  auto it = m_prototypes.find({shape.geometry, filter_key});
  if (it == m_prototypes.end()) {
    const uint32_t compiled = uint32_t(m_c.meshes.size());
    m_c.meshes.push_back(object_space_mesh(mesh, vertex_motion));
    const AccelMesh view = accel_view(m_c.meshes.back(), hit_filter(m_c.meshes.back(), shape.material));
    it = m_prototypes.emplace(std::make_pair(shape.geometry, filter_key),
                              std::make_pair(m_c.accel.add_mesh_prototype(view), compiled)).first;
  }
  object.geometry = it->second.second;
  place_instance(id, it->second.first, m, object);
}

void GeometryCompiler::add_sphere(uint32_t id, const Shape& shape, const DMat4& m, CompiledObject& object) {
  const Sphere& sphere = m_scene.spheres[shape.geometry];
  double scale = 1.0;
  object.geometry = uint32_t(m_c.spheres.size());
  if (is_similarity(m, scale)) {
    const DVec3 center(m * glm::dvec4(sphere.center, 1.0));
    m_c.spheres.push_back({Vec3(center), float(sphere.radius * scale)});
    m_c.accel.add_sphere(id, &m_c.spheres.back());
  } else {
    m_c.spheres.push_back({Vec3(sphere.center), float(sphere.radius)});
    place_instance(id, m_c.accel.add_sphere_prototype(&m_c.spheres.back()), m, object);
  }
}

void GeometryCompiler::add_disk(uint32_t id, const Shape& shape, const DMat4& m, CompiledObject& object) {
  const Disk& disk = m_scene.disks[shape.geometry];
  double scale = 1.0;
  object.geometry = uint32_t(m_c.disks.size());
  if (is_similarity(m, scale)) {
    const DVec3 center(m * glm::dvec4(disk.center, 1.0));
    const DVec3 normal = glm::normalize(glm::transpose(glm::inverse(glm::dmat3(m))) * disk.normal);
    m_c.disks.push_back({Vec3(center), Vec3(normal), float(disk.radius * scale)});
    m_c.accel.add_disk(id, &m_c.disks.back());
  } else {
    m_c.disks.push_back({Vec3(disk.center), Vec3(glm::normalize(disk.normal)), float(disk.radius)});
    place_instance(id, m_c.accel.add_disk_prototype(&m_c.disks.back()), m, object);
  }
}

void GeometryCompiler::place_instance(uint32_t id, uint32_t prototype, const DMat4& m, CompiledObject& object) {
  set_instance_transform(object, m);
  float xfm[12];
  column_major_3x4(object.placement.render_from_object, xfm);
  m_c.accel.add_instance(id, prototype, xfm);
}

}  // namespace lancer
