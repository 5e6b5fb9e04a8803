// Scene::commit(): the camera-relative shift, the geometry (scene/geometry_compiler), the BVH build,
// the lights and the camera media.
#include "lancer/scene/scene.h"

#include "scene/compiled_scene.h"
#include "scene/geometry_compiler.h"

#include "lancer/core/hash.h"
#include "lancer/core/log.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace lancer {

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
  c->motion = render.shutter_close > render.shutter_open && camera.motion.size() >= 2;
  GeometryCompiler geometry(*this, *c);
  for (const Shape& shape : shapes) geometry.add(shape);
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
