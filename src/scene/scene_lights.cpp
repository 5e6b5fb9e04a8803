// Scene::commit()'s lights: delta lights moved to render space, and every shape whose material
// emits turned into an area light of its own kind (rectangle, disk, sphere, triangle mesh).
#include "lancer/scene/scene.h"

#include "scene/compiled_scene.h"

#include "lancer/core/log.h"

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace lancer {
namespace {

/// A quad mesh (4 vertices, triangles 0-1-2 and 0-2-3) that is an exact rectangle in render space.
bool is_rectangle(const TriangleMesh& mesh, const std::vector<DVec3>& p) {
  if (mesh.positions.size() != 4 || mesh.indices != std::vector<uint32_t>{0, 1, 2, 0, 2, 3}) return false;
  const DVec3 eu = p[1] - p[0], ev = p[3] - p[0];
  const double lu = glm::length(eu), lv = glm::length(ev);
  const bool parallelogram = glm::length(p[2] - (p[1] + ev)) <= 1e-9 * (lu + lv);
  return parallelogram && std::abs(glm::dot(eu, ev)) <= 1e-6 * lu * lv && lu > 0.0 && lv > 0.0;
}

/// Which way the front of a triangle faces: its winding's normal, turned to the side of its
/// vertex normals when the mesh has them (as hits decide it: pbrt-v4 and Mitsuba 3 do the same).
DVec3 front_normal(const DVec3& geometric, const TriangleMesh& mesh, const glm::dmat3& normal_matrix, uint32_t a, uint32_t b,
                   uint32_t c) {
  if (mesh.normals.size() != mesh.positions.size()) return geometric;
  const DVec3 ns = normal_matrix * (DVec3(mesh.normals[a]) + DVec3(mesh.normals[b]) + DVec3(mesh.normals[c]));
  return glm::dot(ns, geometric) < 0.0 ? -geometric : geometric;
}

RenderLight mesh_light(const TriangleMesh& mesh, const DMat4& m, const AreaEmission& emission, const UvMapping& map) {
  // the emission slot's uvs (an affine transform commutes with the barycentric blend)
  const std::vector<Vec2>& set = map.set == 1 ? mesh.uvs1 : mesh.uvs;
  auto uv = [&](uint32_t i) { return map.apply(set[i]); };
  const bool mirrored = glm::determinant(glm::dmat3(m)) < 0.0;
  const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(m)));
  std::vector<DVec3> p;
  for (const Vec3& v : mesh.positions) p.push_back(DVec3(m * glm::dvec4(DVec3(v), 1.0)));
  if (is_rectangle(mesh, p)) {
    RectangleLight r;
    r.emission = emission;
    const DVec3 eu = p[1] - p[0], ev = p[3] - p[0];
    const DVec3 front = front_normal(mirrored ? glm::cross(ev, eu) : glm::cross(eu, ev), mesh, normal_matrix, 0, 1, 2);
    // edges in the order whose cross product is the front
    r.swapped = glm::dot(glm::cross(eu, ev), front) < 0.0;
    r.corner = Vec3(p[0]);
    r.edge_u = Vec3(r.swapped ? ev : eu);
    r.edge_v = Vec3(r.swapped ? eu : ev);
    for (size_t i = 0; i < 4 && set.size() == 4; ++i) r.uv[i] = uv(uint32_t(i));
    prepare(r);
    return r;
  }
  TriangleMeshLight t;
  t.emission = emission;
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
    if (mirrored) std::swap(b, c);  // as the baked mesh: the winding keeps the author's front
    EmitterTriangle tri{Vec3(p[a]), Vec3(p[b]), Vec3(p[c])};
    const DVec3 g = glm::cross(p[b] - p[a], p[c] - p[a]);
    const double len = glm::length(g);
    if (len > 0.0) tri.n = Vec3(front_normal(g / len, mesh, normal_matrix, a, b, c));
    if (!set.empty()) tri.uv0 = uv(a), tri.uv1 = uv(b), tri.uv2 = uv(c);
    t.triangles.push_back(tri);  // zero-area ones too: triangle i = primitive i (never picked)
  }
  prepare(t);
  return t;
}

}  // namespace

void Scene::build_lights(Compiled& c) const {
  for (const Light& light : lights) {
    const Vec3 position(light.position - c.origin);
    const Vec3 direction(glm::normalize(light.direction));
    switch (light.kind) {
      case LightKind::Point: c.lights.push_back(PointLight{position, light.intensity, light.range}); break;
      case LightKind::Spot:
        c.lights.push_back(SpotLight{position, direction, light.intensity, light.cos_inner, light.cos_outer, light.range});
        break;
      case LightKind::Directional: c.lights.push_back(DirectionalLight{direction, light.intensity}); break;
    }
  }
  const DMat4 render_from_world = glm::translate(DMat4(1.0), -c.origin);
  c.light_of_object.assign(shapes.size(), -1);
  for (uint32_t id = 0; id < shapes.size(); ++id) {
    const Shape& shape = shapes[id];
    const Material& mat = materials[shape.material];
    if (!mat.emits()) continue;
    const CompiledObject& object = c.objects[id];
    const std::string name = shape.name.empty() ? fmt::format("shape {}", id) : fmt::format("shape \"{}\"", shape.name);
    AreaEmission e{mat.emission, mat.emission_texture, mat.back_face == BackFace::Shade, id};
    if (!object.motion.empty() || (shape.kind == GeometryKind::Mesh && !c.meshes[object.geometry].motion_steps.empty())) {
      warn_once("emitter-moving", "a moving emissive shape is visible but not sampled as a light");
      continue;
    }
    if (shape.kind != GeometryKind::Mesh && object.instanced) {
      warn_once("emitter-ellipsoid", "an emissive sphere or disk under a non-uniform scale is visible but not sampled as a light");
      continue;
    }
    RenderLight light;
    if (shape.kind == GeometryKind::Sphere) {
      SphereLight s{e, c.spheres[object.geometry].center, c.spheres[object.geometry].radius};
      prepare(s);
      light = s;
    } else if (shape.kind == GeometryKind::Disk) {
      DiskLight d;
      d.emission = e;
      d.center = c.disks[object.geometry].center;
      d.normal = c.disks[object.geometry].normal;
      d.radius = c.disks[object.geometry].radius;
      prepare(d);
      light = d;
    } else {
      light = mesh_light(meshes[shape.geometry], render_from_world * shape.world_at(render.shutter_open), e, mat.emission_uv);
    }
    if (!(power(light) > 0.0f) || !std::isfinite(power(light))) {
      warn_once("emitter-no-power:" + name, fmt::format("{}: emissive, but it has no area or no power: it is not sampled as a light", name));
      continue;
    }
    c.light_of_object[id] = int32_t(c.lights.size());
    c.area_lights.push_back(uint32_t(c.lights.size()));
    c.lights.push_back(std::move(light));
  }
  if (environment.enabled) {
    EnvironmentLight env;
    env.radiance = environment.radiance * environment.scale;
    const double angle = glm::radians(environment.rotate_y_degrees);
    env.cos_rotation = float(std::cos(angle));
    env.sin_rotation = float(std::sin(angle));
    if (!environment.texels.empty()) env.image = make_environment_image(environment.width, environment.height, environment.texels);
    const Bounds3 b = summary().bounds;
    env.scene_radius = b.empty() ? 1.0f : std::max(1e-6f, float(0.5 * glm::length(b.hi - b.lo)));
    c.environment_light = int32_t(c.lights.size());
    c.area_lights.push_back(uint32_t(c.lights.size()));
    c.lights.push_back(std::move(env));
  }
  double total = 0.0;
  for (uint32_t i : c.area_lights) total += power(c.lights[i]);
  double run = 0.0;
  for (uint32_t i : c.area_lights) c.area_light_cdf.push_back(float((run += power(c.lights[i])) / total));
}

}  // namespace lancer
