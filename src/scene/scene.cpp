// Scene::commit(): the camera-relative shift, baking or instancing of shapes, and the BVH build.
#include "lancer/scene/scene.h"

#include "scene/compiled_scene.h"

#include "lancer/core/hash.h"
#include "lancer/core/log.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <map>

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

Scene::Scene() = default;
Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

SceneSummary Scene::summary() const {
  SceneSummary s;
  s.shapes = shapes.size();
  s.lights = lights.size();
  s.materials = materials.size();
  std::vector<int> uses(meshes.size(), 0);
  for (const Shape& shape : shapes) {
    if (materials[shape.material].emits()) ++s.emitters;
    if (shape.kind == GeometryKind::Mesh) {
      ++uses[shape.geometry];
      const TriangleMesh& mesh = meshes[shape.geometry];
      s.triangles += mesh.triangle_count();
      const DMat4 w = shape.world_at(render.shutter_open);
      for (const Vec3& p : mesh.positions) s.bounds.extend(DVec3(w * glm::dvec4(DVec3(p), 1.0)));
    } else if (shape.kind == GeometryKind::Disk) {
      ++s.disks;
      const Disk& d = disks[shape.geometry];
      for (int corner = 0; corner < 8; ++corner) {
        const DVec3 o(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
        s.bounds.extend(DVec3(shape.world_at(render.shutter_open) * glm::dvec4(d.center + d.radius * o, 1.0)));
      }
    } else {
      ++s.spheres;
      const Sphere& sp = spheres[shape.geometry];
      for (int corner = 0; corner < 8; ++corner) {
        const DVec3 o(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
        s.bounds.extend(DVec3(shape.world_at(render.shutter_open) * glm::dvec4(sp.center + sp.radius * o, 1.0)));
      }
    }
  }
  for (size_t i = 0; i < meshes.size(); ++i) {
    if (uses[i] > 0) s.unique_triangles += meshes[i].triangle_count();
    if (uses[i] > 1) s.instanced_shapes += size_t(uses[i]);
  }
  return s;
}

Mat4 motion_transform(const std::vector<InstanceStep>& steps, float t) {
  const float u = std::clamp(t, 0.0f, 1.0f) * float(steps.size() - 1);
  const size_t i = std::min(size_t(u), steps.size() - 2);
  const float f = u - float(i);
  const InstanceStep& a = steps[i];
  const InstanceStep& b = steps[i + 1];
  const glm::quat qa(a.rotation.w, a.rotation.x, a.rotation.y, a.rotation.z), qb(b.rotation.w, b.rotation.x, b.rotation.y, b.rotation.z);
  Mat4 m = glm::mat4_cast(glm::slerp(qa, qb, f));
  const Vec3 s = glm::mix(a.scale, b.scale, f);
  m[0] *= s.x;
  m[1] *= s.y;
  m[2] *= s.z;
  m[3] = Vec4(glm::mix(a.translation, b.translation, f), 1.0f);
  return m;
}

void Scene::commit(const AccelOptions& options) {
  auto c = std::make_unique<Compiled>(options);
  c->origin = camera.motion.empty() ? camera.position : camera.motion.front().position;
  // a camera far from a small scene (1e4 times its size): render space is centred on the scene,
  // so the geometry keeps its float precision, and camera rays start near it
  const Bounds3 bounds = summary().bounds;
  bool far_camera = false;
  if (!bounds.empty() && camera.motion.empty()) {
    const DVec3 centre = 0.5 * (bounds.lo + bounds.hi);
    const double radius = 0.5 * glm::length(bounds.hi - bounds.lo);
    if (radius > 0.0 && glm::length(camera.position - centre) > 1e4 * radius) {
      c->origin = centre;
      far_camera = true;
    }
  }
  const DMat4 render_from_world = glm::translate(DMat4(1.0), -c->origin);
  const bool shutter = render.shutter_close > render.shutter_open;
  c->motion = shutter && camera.motion.size() >= 2;

  std::vector<int> uses(meshes.size(), 0);
  size_t sphere_count = 0;
  for (const Shape& shape : shapes) {
    if (shape.kind == GeometryKind::Mesh) ++uses[shape.geometry];
    else ++sphere_count;
  }
  // prototypes per (mesh, filtered material or -1): coverage and culling belong to the geometry
  std::map<std::pair<uint32_t, int>, std::pair<uint32_t, uint32_t>> prototypes;  // -> (accel prototype, compiled mesh)
  auto filtered = [&](uint32_t material) {
    const Material& mat = materials[material];
    return mat.alpha_mode != AlphaMode::Opaque || culls_back_faces(mat);
  };
  auto hit_filter = [&](const CompiledMesh& mesh, uint32_t material) -> const HitFilter* {
    if (!filtered(material)) return nullptr;
    const Material& mat = materials[material];
    SurfaceFilter& f = c->filters.emplace_back();
    f.mesh = &mesh;
    f.material = &mat;
    f.texture = mat.albedo_texture >= 0 ? &textures[size_t(mat.albedo_texture)] : nullptr;
    f.alpha = mat.alpha_mode != AlphaMode::Opaque;
    f.cull_back = culls_back_faces(mat);
    f.filter = {accept_hit, &f};
    return &f.filter;
  };

  for (const Shape& shape : shapes) {
    const uint32_t id = uint32_t(c->objects.size());
    CompiledObject object;
    object.kind = shape.kind;
    object.material = shape.material;
    const Material& mat = materials[shape.material];
    object.needs_uv = mat.albedo_texture >= 0 || mat.metallic_roughness_texture >= 0 || mat.normal_texture >= 0 ||
                      mat.emission_texture >= 0 || mat.transmission_texture >= 0;
    const DMat4 m = render_from_world * shape.world_at(render.shutter_open);
    const bool moving = shutter && shape.motion.size() >= 2;
    c->motion |= moving;
    if (moving) {
      // a moving shape is its own prototype, placed by an instance with motion steps
      uint32_t prototype = 0;
      object.geometry = uint32_t(shape.kind == GeometryKind::Mesh ? c->meshes.size()
                                 : shape.kind == GeometryKind::Sphere ? c->spheres.size() : c->disks.size());
      if (shape.kind == GeometryKind::Mesh) {
        const TriangleMesh& mesh = meshes[shape.geometry];
        const bool vertex_motion = shutter && mesh.motion_positions.size() >= 2;
        c->meshes.push_back(object_space_mesh(mesh, vertex_motion));
        prototype = c->accel.add_mesh_prototype(accel_view(c->meshes.back(), hit_filter(c->meshes.back(), shape.material)));
      } else if (shape.kind == GeometryKind::Sphere) {
        const Sphere& sphere = spheres[shape.geometry];
        c->spheres.push_back({Vec3(sphere.center), float(sphere.radius)});
        prototype = c->accel.add_sphere_prototype(&c->spheres.back());
      } else {
        const Disk& disk = disks[shape.geometry];
        c->disks.push_back({Vec3(disk.center), Vec3(glm::normalize(disk.normal)), float(disk.radius)});
        prototype = c->accel.add_disk_prototype(&c->disks.back());
      }
      set_motion(object, motion_steps(shape, render.shutter_open, render.shutter_close, c->origin));
      c->accel.add_motion_instance(id, prototype, object.motion);
      c->objects.push_back(object);
      continue;
    }
    if (shape.kind == GeometryKind::Mesh) {
      const TriangleMesh& mesh = meshes[shape.geometry];
      const bool vertex_motion = shutter && mesh.motion_positions.size() >= 2;
      c->motion |= vertex_motion;
      if (uses[shape.geometry] == 1) {
        object.geometry = uint32_t(c->meshes.size());
        c->meshes.push_back(baked_mesh(mesh, m, vertex_motion));
        c->accel.add_mesh(id, accel_view(c->meshes.back(), hit_filter(c->meshes.back(), shape.material)));
      } else {
        const int filter_key = filtered(shape.material) ? int(shape.material) : -1;
        auto it = prototypes.find({shape.geometry, filter_key});
        if (it == prototypes.end()) {
          const uint32_t compiled = uint32_t(c->meshes.size());
          c->meshes.push_back(object_space_mesh(mesh, vertex_motion));
          const AccelMesh view = accel_view(c->meshes.back(), hit_filter(c->meshes.back(), shape.material));
          it = prototypes.emplace(std::make_pair(shape.geometry, filter_key),
                                  std::make_pair(c->accel.add_mesh_prototype(view), compiled)).first;
        }
        object.geometry = it->second.second;
        set_instance_transform(object, m);
        float xfm[12];
        column_major_3x4(object.placement.render_from_object, xfm);
        c->accel.add_instance(id, it->second.first, xfm);
      }
    } else if (shape.kind == GeometryKind::Sphere) {
      const Sphere& sphere = spheres[shape.geometry];
      double scale = 1.0;
      object.geometry = uint32_t(c->spheres.size());
      if (is_similarity(m, scale)) {
        const DVec3 center(m * glm::dvec4(sphere.center, 1.0));
        c->spheres.push_back({Vec3(center), float(sphere.radius * scale)});
        c->accel.add_sphere(id, &c->spheres.back());
      } else {
        c->spheres.push_back({Vec3(sphere.center), float(sphere.radius)});
        set_instance_transform(object, m);
        float xfm[12];
        column_major_3x4(object.placement.render_from_object, xfm);
        c->accel.add_instance(id, c->accel.add_sphere_prototype(&c->spheres.back()), xfm);
      }
    } else {
      const Disk& disk = disks[shape.geometry];
      double scale = 1.0;
      object.geometry = uint32_t(c->disks.size());
      if (is_similarity(m, scale)) {
        const DVec3 center(m * glm::dvec4(disk.center, 1.0));
        const DVec3 normal = glm::normalize(glm::transpose(glm::inverse(glm::dmat3(m))) * disk.normal);
        c->disks.push_back({Vec3(center), Vec3(normal), float(disk.radius * scale)});
        c->accel.add_disk(id, &c->disks.back());
      } else {
        c->disks.push_back({Vec3(disk.center), Vec3(glm::normalize(disk.normal)), float(disk.radius)});
        set_instance_transform(object, m);
        float xfm[12];
        column_major_3x4(object.placement.render_from_object, xfm);
        c->accel.add_instance(id, c->accel.add_disk_prototype(&c->disks.back()), xfm);
      }
    }
    c->objects.push_back(object);
  }
  c->accel.commit();
  build_lights(*c);
  c->camera = CameraRays(camera, render.width, render.height, render.shutter_open, render.shutter_close, c->origin);
  if (far_camera) {
    const double radius = 0.5 * glm::length(bounds.hi - bounds.lo);
    c->camera.set_far(camera.position - c->origin, glm::length(camera.position - c->origin) - 2.0 * radius);
  }
  m_compiled = std::move(c);
  if (!far_camera) find_camera_media();  // a far camera is outside everything
}

void Scene::find_camera_media() {
  // walk a ray from the camera: a dielectric first met from its back side encloses the camera
  Ray ray;
  ray.d = m_compiled->camera.forward();
  std::vector<uint32_t> seen;
  for (int i = 0; i < 256; ++i) {
    SurfaceInteraction si;
    if (!intersect(ray, si)) break;
    const Material& m = materials[si.material];
    const bool dielectric = m.kind == MaterialKind::Dielectric || (m.kind == MaterialKind::Pbr && m.transmission > 0.0f && !m.thin_walled);
    if (dielectric && std::find(seen.begin(), seen.end(), si.material) == seen.end()) {
      seen.push_back(si.material);
      if (glm::dot(ray.d, si.ng) > 0.0f) m_compiled->camera_media.push(si.material, m.priority);
    }
    const float d = glm::dot(glm::abs(si.ng), si.p_error);
    Vec3 o = si.p + (glm::dot(ray.d, si.ng) > 0.0f ? d : -d) * si.ng;
    o += ray.d * (1e-6f * (glm::length(o) + 1e-30f));
    ray.o = o;
  }
}

const MediumStack& Scene::camera_media() const { return m_compiled->camera_media; }

DVec3 Scene::render_origin() const { return m_compiled->origin; }
bool Scene::has_motion() const { return m_compiled->motion; }
const std::vector<RenderLight>& Scene::render_lights() const { return m_compiled->lights; }
const std::vector<uint32_t>& Scene::area_lights() const { return m_compiled->area_lights; }
const std::vector<float>& Scene::area_light_power_cdf() const { return m_compiled->area_light_cdf; }
int32_t Scene::light_of_object(uint32_t object) const { return m_compiled->light_of_object[object]; }
int32_t Scene::environment_light() const { return m_compiled->environment_light; }
const CameraRays& Scene::camera_rays() const { return m_compiled->camera; }
bool Scene::occluded(const Ray& ray) const { return m_compiled->accel.occluded(ray); }

const EmbreeAccel& Scene::accel() const { return m_compiled->accel; }

}  // namespace lancer
