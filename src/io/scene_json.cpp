// Native JSON scenes: camera, render settings, named materials, shapes and delta lights.
#include "lancer/io/scene_json.h"

#include "io/json_overrides.h"
#include "io/json_reader.h"
#include "io/json_transform.h"
#include "lancer/core/error.h"
#include "lancer/io/asset_path.h"
#include "lancer/io/environment_loader.h"
#include "lancer/io/obj_reader.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace lancer {
namespace {

constexpr const char* format_tag = "lancer-scene/1";

struct Parser {
  std::string file;
  std::string base_dir;
  GltfOptions gltf;
  Scene scene;
  std::map<std::string, uint32_t> material_ids;
  std::map<std::string, uint32_t> obj_meshes;  // file path -> mesh index, so reuse instances

  void camera(JsonObject c) {
    const std::string type = c.get_string("type", "perspective");
    if (type != "perspective") c.fail("type", fmt::format("unknown camera type \"{}\" (expected perspective)", type));
    Camera& cam = scene.camera;
    cam.position = c.get_vec3("position");
    cam.look_at = c.get_vec3("look_at");
    cam.up = c.get_vec3("up", DVec3(0, 1, 0));
    cam.fov_y_degrees = float(c.get_number("fov_y", 40.0));
    cam.aperture_radius = float(c.get_number("aperture_radius", 0.0));
    if (cam.aperture_radius < 0.0f) c.fail("aperture_radius", "must be >= 0");
    cam.focus_distance = float(c.get_number("focus_distance", 0.0));
    if (cam.focus_distance < 0.0f) c.fail("focus_distance", "must be > 0 (or 0 for the distance to look_at)");
    cam.blades = int(c.get_int("blades", 0, 0, 64));
    if (cam.blades == 1 || cam.blades == 2) c.fail("blades", "needs at least 3 blades (0 = round)");
    if (!(cam.fov_y_degrees > 0.0f && cam.fov_y_degrees < 180.0f)) c.fail("fov_y", "expected a field of view in (0, 180) degrees");
    const DVec3 forward = cam.look_at - cam.position;
    if (glm::length(forward) == 0.0) c.fail("look_at", "equals the camera position");
    if (glm::length(glm::cross(forward, cam.up)) == 0.0) c.fail("up", "is parallel to the viewing direction");
    if (c.has("motion")) {
      const auto& a = c.value("motion");
      if (!a.is_array() || a.size() < 2) c.fail("motion", "expected an array of at least 2 poses");
      for (size_t i = 0; i < a.size(); ++i) {
        JsonObject k(a[i], file, fmt::format("{}[{}]", c.child_path("motion"), i));
        CameraKey key;
        key.time = k.get_number("time");
        key.position = k.get_vec3("position");
        key.look_at = k.get_vec3("look_at");
        key.up = k.get_vec3("up", DVec3(0, 1, 0));
        if (glm::length(glm::cross(key.look_at - key.position, key.up)) == 0.0) k.fail("up", "is parallel to the viewing direction");
        if (!cam.motion.empty() && !(key.time > cam.motion.back().time)) k.fail("time", "poses must be in increasing time");
        k.check_unused({"time", "position", "look_at", "up"});
        cam.motion.push_back(key);
      }
    }
    c.check_unused({"type", "position", "look_at", "up", "fov_y", "aperture_radius", "focus_distance", "blades", "motion"});
  }

  void render(JsonObject r) {
    RenderSettings& s = scene.render;
    s.width = int(r.get_int("width", s.width, 1, 32768));
    s.height = int(r.get_int("height", s.height, 1, 32768));
    s.spp = int(r.get_int("spp", s.spp, 1, 1 << 20));
    s.max_depth = int(r.get_int("max_depth", s.max_depth, 0, 100000));
    s.split_depth = int(r.get_int("split_depth", s.split_depth, 0, split_at_every_depth));
    s.seed = uint32_t(r.get_int("seed", s.seed, 0, 0xffffffffLL));
    s.background = r.get_color("background", s.background);
    s.sampler = r.get_string("sampler", s.sampler);
    SamplerKind sk;
    if (!parse_sampler_kind(s.sampler, sk)) r.fail("sampler", fmt::format("unknown sampler \"{}\" (expected regular, stratified, independent, sobol or zsobol)", s.sampler));
    if (r.has("filter")) {
      JsonObject f = r.object("filter");
      s.filter = f.get_string("type");
      FilterKind fk;
      if (!parse_filter_kind(s.filter, fk)) f.fail("type", fmt::format("unknown filter \"{}\" (expected box, tent, gaussian or mitchell)", s.filter));
      s.filter_radius = float(f.get_number("radius", 0.0));
      if (f.has("radius") && !(s.filter_radius >= 0.5f && s.filter_radius <= 8.0f)) f.fail("radius", "expected a radius in [0.5, 8] pixels");
      f.check_unused({"type", "radius"});
    }
    s.light_samples = int(r.get_int("light_samples", s.light_samples, 0, 4096));
    s.glossy_samples = int(r.get_int("glossy_samples", s.glossy_samples, 1, 4096));
    if (r.has("shutter")) {
      const auto& a = r.value("shutter");
      if (!a.is_array() || a.size() != 2 || !a[0].is_number() || !a[1].is_number()) r.fail("shutter", "expected [open, close] in seconds");
      s.shutter_open = a[0].get<double>();
      s.shutter_close = a[1].get<double>();
      if (!(s.shutter_close >= s.shutter_open)) r.fail("shutter", "close must not be before open");
    }
    if (r.has("light_sampling")) {
      const std::string ls = r.get_string("light_sampling");
      if (!parse_light_sampling(ls, s.light_sampling)) r.fail("light_sampling", fmt::format("unknown strategy \"{}\" (expected area, solid-angle or auto)", ls));
    }
    r.check_unused({"width", "height", "spp", "max_depth", "split_depth", "seed", "background", "sampler", "filter", "light_samples", "light_sampling", "glossy_samples", "shutter"});
  }

  void material(const std::string& name, JsonObject m) {
    Material mat;
    mat.name = name;
    const std::string type = m.get_string("type");
    mat.ambient = m.get_color("ambient", mat.ambient);
    if (type == "diffuse") {
      mat.kind = MaterialKind::Diffuse;
      if (m.has("albedo") && m.value("albedo").is_object()) {
        JsonObject t = m.object("albedo");
        JsonObject c = t.object("checker");
        t.check_unused({"checker"});
        Texture tex;
        tex.even = Vec4(c.get_color("even", Vec3(tex.even)), 1.0f);
        tex.odd = Vec4(c.get_color("odd", Vec3(tex.odd)), 1.0f);
        tex.scale = float(c.get_number("scale", tex.scale));
        if (!(tex.scale > 0.0f)) c.fail("scale", "must be > 0");
        c.check_unused({"even", "odd", "scale"});
        mat.albedo = Rgb(1.0f);
        mat.albedo_texture = int32_t(scene.textures.size());
        scene.textures.push_back(tex);
      } else {
        mat.albedo = m.get_color("albedo", mat.albedo);
      }
      mat.highlight = m.get_color("specular", mat.highlight);
      mat.highlight_exponent = float(m.get_number("exponent", 0.0));
      if (mat.highlight_exponent < 0.0f) m.fail("exponent", "must be >= 0");
      mat.back_face = m.get_bool("two_sided", true) ? BackFace::Shade : BackFace::Black;
      mat.emission = m.get_color("emission", mat.emission);
      m.check_unused({"type", "albedo", "specular", "exponent", "ambient", "two_sided", "emission"});
    } else if (type == "mirror") {
      mat.kind = MaterialKind::Mirror;
      mat.reflectance = m.get_color("reflectance", mat.reflectance);
      mat.roughness = float(m.get_number("roughness", 0.0));
      if (!(mat.roughness >= 0.0f && mat.roughness <= 1.0f)) m.fail("roughness", "must be in [0, 1]");
      m.check_unused({"type", "reflectance", "roughness", "ambient"});
    } else if (type == "dielectric") {
      mat.kind = MaterialKind::Dielectric;
      mat.ior = float(m.get_number("ior", 1.5));
      if (!(mat.ior > 0.0f)) m.fail("ior", fmt::format("must be > 0, got {}", mat.ior));
      if (m.has("absorption")) {
        JsonObject a = m.object("absorption");
        const Vec3 color = a.get_color("color", Vec3(1.0f));
        const double distance = a.get_number("distance", 1.0);
        if (!(distance > 0.0)) a.fail("distance", "must be > 0");
        for (int i = 0; i < 3; ++i) {
          if (color[i] <= 0.0f || color[i] > 1.0f) a.fail("color", "components must be in (0, 1]: the fraction left after `distance`");
          mat.sigma_a[i] = float(-std::log(double(color[i])) / distance);
        }
        a.check_unused({"color", "distance"});
      }
      mat.roughness = float(m.get_number("roughness", 0.0));
      if (!(mat.roughness >= 0.0f && mat.roughness <= 1.0f)) m.fail("roughness", "must be in [0, 1]");
      mat.priority = int(m.get_int("priority", 0, -1000, 1000));
      m.check_unused({"type", "ior", "roughness", "absorption", "priority", "ambient"});
    } else {
      m.fail("type", fmt::format("unknown material type \"{}\" (expected diffuse, mirror or dielectric)", type));
    }
    material_ids[name] = uint32_t(scene.materials.size());
    scene.materials.push_back(mat);
  }

  uint32_t material_ref(JsonObject& s) {
    const std::string name = s.get_string("material");
    auto it = material_ids.find(name);
    if (it == material_ids.end()) {
      std::string known;
      for (const auto& [k, v] : material_ids) known += (known.empty() ? "" : ", ") + k;
      s.fail("material", fmt::format("unknown material \"{}\" (defined: {})", name, known.empty() ? "none" : known));
    }
    return it->second;
  }

  /// The analytic geometry keys (center, radius; normal for disks) shared by shapes and area lights.
  void add_sphere(JsonObject& o, Shape& shape) {
    Sphere sphere;
    sphere.center = o.get_vec3("center", DVec3(0.0));
    sphere.radius = o.get_number("radius", 1.0);
    if (!(sphere.radius > 0.0)) o.fail("radius", "must be > 0");
    shape.kind = GeometryKind::Sphere;
    shape.geometry = uint32_t(scene.spheres.size());
    scene.spheres.push_back(sphere);
  }

  void add_disk(JsonObject& o, Shape& shape, const DVec3& default_normal) {
    Disk disk;
    disk.center = o.get_vec3("center", DVec3(0.0));
    disk.normal = o.get_vec3("normal", default_normal);
    if (glm::length(disk.normal) == 0.0) o.fail("normal", "has zero length");
    disk.normal = glm::normalize(disk.normal);
    disk.radius = o.get_number("radius", 1.0);
    if (!(disk.radius > 0.0)) o.fail("radius", "must be > 0");
    shape.kind = GeometryKind::Disk;
    shape.geometry = uint32_t(scene.disks.size());
    scene.disks.push_back(disk);
  }

  uint32_t add_mesh(TriangleMesh mesh) {
    scene.meshes.push_back(std::move(mesh));
    return uint32_t(scene.meshes.size() - 1);
  }

  std::vector<Vec3> vec3_list(JsonObject& s, const std::string& key) {
    const auto& a = s.value(key);
    if (!a.is_array()) s.fail(key, "expected an array of [x, y, z]");
    std::vector<Vec3> out;
    for (size_t i = 0; i < a.size(); ++i) out.emplace_back(json_vec3(a[i], file, fmt::format("{}[{}]", s.child_path(key), i)));
    return out;
  }

  /// Rigid motion keys: [{"time": t, "translate": v, "rotate": {"axis", "degrees"}, "scale": s}, ...]
  std::vector<TransformKey> read_motion(JsonObject& s) {
    const auto& a = s.value("motion");
    if (!a.is_array() || a.size() < 2) s.fail("motion", "expected an array of at least 2 keys");
    std::vector<TransformKey> keys;
    for (size_t i = 0; i < a.size(); ++i) {
      JsonObject k(a[i], file, fmt::format("{}[{}]", s.child_path("motion"), i));
      TransformKey key;
      key.time = k.get_number("time");
      key.translation = k.get_vec3("translate", DVec3(0.0));
      if (k.has("rotate")) {
        JsonObject r = k.object("rotate");
        const DVec3 axis = r.get_vec3("axis");
        if (glm::length(axis) == 0.0) r.fail("axis", "rotation axis has zero length");
        key.rotation = glm::angleAxis(glm::radians(r.get_number("degrees")), glm::normalize(axis));
        r.check_unused({"axis", "degrees"});
      }
      if (k.has("scale")) {
        const auto& sc = k.value("scale");
        key.scale = sc.is_number() ? DVec3(sc.get<double>()) : json_vec3(sc, file, k.child_path("scale"));
      }
      if (!keys.empty() && !(key.time > keys.back().time)) k.fail("time", "keys must be in increasing time");
      k.check_unused({"time", "translate", "rotate", "scale"});
      keys.push_back(key);
    }
    return keys;
  }

  TriangleMesh inline_mesh(JsonObject& s) {
    TriangleMesh mesh;
    mesh.positions = vec3_list(s, "positions");
    const auto& idx = s.value("indices");
    if (!idx.is_array() || idx.size() % 3 != 0 || idx.empty()) s.fail("indices", "expected a non-empty array of 3 integers per triangle");
    for (size_t i = 0; i < idx.size(); ++i) {
      if (!idx[i].is_number_integer() || idx[i].get<long long>() < 0 || idx[i].get<long long>() >= (long long)mesh.positions.size()) {
        s.fail("indices", fmt::format("element {} is not a vertex index (0 to {})", i, mesh.positions.size() - 1));
      }
      mesh.indices.push_back(idx[i].get<uint32_t>());
    }
    if (s.has("normals")) {
      mesh.normals = vec3_list(s, "normals");
      if (mesh.normals.size() != mesh.positions.size()) s.fail("normals", "needs one normal per position");
    }
    if (s.has("motion_positions")) {
      // vertex motion: positions at evenly spaced times over the shutter
      const auto& steps = s.value("motion_positions");
      if (!steps.is_array() || steps.size() < 2) s.fail("motion_positions", "expected at least 2 arrays of positions");
      for (size_t k = 0; k < steps.size(); ++k) {
        std::vector<Vec3> step;
        if (!steps[k].is_array()) s.fail("motion_positions", fmt::format("step {} is not an array", k));
        for (size_t i = 0; i < steps[k].size(); ++i) {
          step.emplace_back(json_vec3(steps[k][i], file, fmt::format("{}[{}][{}]", s.child_path("motion_positions"), k, i)));
        }
        if (step.size() != mesh.positions.size()) {
          s.fail("motion_positions", fmt::format("step {} has {} positions, expected {}", k, step.size(), mesh.positions.size()));
        }
        mesh.motion_positions.push_back(std::move(step));
      }
    }
    return mesh;
  }

  /// The file a "file" key names, found by resolve_asset; fails naming the places tried.
  std::string asset(JsonObject& s, const char* kind) {
    const std::string rel = s.get_string("file");
    std::vector<std::string> tried;
    const std::string path = resolve_asset(base_dir, rel, &tried);
    if (path.empty()) {
      std::string places;
      for (const std::string& t : tried) places += (places.empty() ? "" : ", ") + t;
      s.fail("file", fmt::format("{} file \"{}\" not found (looked in: {})", kind, rel, places));
    }
    return path;
  }

  uint32_t obj_mesh(JsonObject& s) {
    const std::string path = asset(s, "OBJ");
    auto it = obj_meshes.find(path);
    if (it != obj_meshes.end()) return it->second;
    const uint32_t id = add_mesh(read_obj(path));
    obj_meshes[path] = id;
    return id;
  }

  void shape(JsonObject s) {
    Shape shape;
    shape.name = s.get_string("name", "");
    const std::string type = s.get_string("type");
    if (type != "gltf" || s.has("material")) shape.material = material_ref(s);
    shape.world_from_object = read_transform(s, file);
    if (s.has("motion")) {
      if (s.has("transform")) s.fail("motion", "a shape has either a transform or motion keys, not both");
      shape.motion = read_motion(s);
    }
    if (type == "sphere") {
      add_sphere(s, shape);
      s.check_unused({"type", "name", "material", "transform", "motion", "center", "radius"});
    } else if (type == "disk") {
      add_disk(s, shape, DVec3(0, 0, 1));
      s.check_unused({"type", "name", "material", "transform", "motion", "center", "normal", "radius"});
    } else if (type == "quad") {
      const std::vector<Vec3> v = vec3_list(s, "vertices");
      if (v.size() != 4) s.fail("vertices", "a quad needs 4 vertices");
      if (glm::length(glm::cross(v[1] - v[0], v[3] - v[0])) == 0.0f) s.fail("vertices", "the quad has zero area");
      shape.geometry = add_mesh(make_quad_mesh(v[0], v[1], v[2], v[3]));
      s.check_unused({"type", "name", "material", "transform", "motion", "vertices"});
    } else if (type == "box") {
      const DVec3 lo = s.get_vec3("min"), hi = s.get_vec3("max");
      if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)) s.fail("max", "must be greater than min on every axis");
      shape.geometry = add_mesh(make_box_mesh(Vec3(lo), Vec3(hi)));
      s.check_unused({"type", "name", "material", "transform", "motion", "min", "max"});
    } else if (type == "gltf") {
      const std::string path = asset(s, "glTF");
      s.check_unused({"type", "name", "material", "transform", "file"});
      append_gltf(scene, path, shape.world_from_object, gltf);
      return;  // the file's own shapes and materials were added
    } else if (type == "mesh") {
      shape.geometry = s.has("file") ? obj_mesh(s) : add_mesh(inline_mesh(s));
      s.check_unused({"type", "name", "material", "transform", "motion", "file", "positions", "indices", "normals", "motion_positions"});
    } else {
      s.fail("type", fmt::format("unknown shape type \"{}\" (expected sphere, disk, quad, box, mesh or gltf)", type));
    }
    scene.shapes.push_back(shape);
  }

  void light(JsonObject l) {
    Light light;
    light.name = l.get_string("name", "");
    const std::string type = l.get_string("type");
    if (type == "point") {
      light.kind = LightKind::Point;
      light.position = l.get_vec3("position");
      light.intensity = l.get_color("intensity", Vec3(1.0f));
      l.check_unused({"type", "name", "position", "intensity"});
    } else if (type == "spot") {
      light.kind = LightKind::Spot;
      light.position = l.get_vec3("position");
      const DVec3 dir = l.has("look_at") ? l.get_vec3("look_at") - light.position : l.get_vec3("direction");
      if (glm::length(dir) == 0.0) l.fail(l.has("look_at") ? "look_at" : "direction", "gives a zero-length direction");
      light.direction = glm::normalize(dir);
      light.intensity = l.get_color("intensity", Vec3(1.0f));
      const double outer = l.get_number("outer_angle", 30.0);
      const double inner = l.get_number("inner_angle", 0.0);
      if (!(outer > 0.0 && outer <= 90.0)) l.fail("outer_angle", "expected a half-angle in (0, 90] degrees");
      if (!(inner >= 0.0 && inner <= outer)) l.fail("inner_angle", "expected a half-angle in [0, outer_angle] degrees");
      light.cos_inner = float(std::cos(glm::radians(inner)));
      light.cos_outer = float(std::cos(glm::radians(outer)));
      l.check_unused({"type", "name", "position", "look_at", "direction", "intensity", "inner_angle", "outer_angle"});
    } else if (type == "directional") {
      light.kind = LightKind::Directional;
      const DVec3 dir = l.get_vec3("direction");
      if (glm::length(dir) == 0.0) l.fail("direction", "has zero length");
      light.direction = glm::normalize(dir);
      light.intensity = l.get_color("irradiance", Vec3(1.0f));
      l.check_unused({"type", "name", "direction", "irradiance"});
    } else if (type == "quad" || type == "disk" || type == "sphere") {
      area_light(l, type);
      return;
    } else {
      l.fail("type", fmt::format("unknown light type \"{}\" (expected point, spot, directional, quad, disk or sphere)", type));
    }
    scene.lights.push_back(light);
  }

  /// An area light: an emissive shape with a black, non-reflecting surface, visible to camera
  /// and specular rays, sampled by the integrator as a light.
  void area_light(JsonObject& l, const std::string& type) {
    Material m;
    m.name = l.path();
    m.albedo = Rgb(0.0f);
    m.emission = l.get_color("radiance", Vec3(1.0f));
    m.back_face = l.get_bool("two_sided", false) ? BackFace::Shade : BackFace::Black;
    Shape shape;
    shape.name = l.get_string("name", "");
    shape.material = uint32_t(scene.materials.size());
    scene.materials.push_back(m);
    shape.world_from_object = read_transform(l, file);
    if (type == "quad") {
      const std::vector<Vec3> v = vec3_list(l, "vertices");
      if (v.size() != 4) l.fail("vertices", "a quad needs 4 vertices");
      if (glm::length(glm::cross(v[1] - v[0], v[3] - v[0])) == 0.0f) l.fail("vertices", "the quad has zero area");
      shape.geometry = add_mesh(make_quad_mesh(v[0], v[1], v[2], v[3]));
      l.check_unused({"type", "name", "radiance", "two_sided", "transform", "vertices"});
    } else if (type == "disk") {
      add_disk(l, shape, DVec3(0, -1, 0));  // a disk light faces down by default
      l.check_unused({"type", "name", "radiance", "two_sided", "transform", "center", "normal", "radius"});
    } else {
      add_sphere(l, shape);
      l.check_unused({"type", "name", "radiance", "two_sided", "transform", "center", "radius"});
    }
    scene.shapes.push_back(shape);
  }

  template <typename F>
  void each(JsonObject& root, const std::string& key, F&& f) {
    if (!root.has(key)) return;
    const auto& a = root.value(key);
    if (!a.is_array()) root.fail(key, fmt::format("expected an array, got {}", json_type_name(a)));
    for (size_t i = 0; i < a.size(); ++i) f(JsonObject(a[i], file, fmt::format("{}[{}]", key, i)));
  }

  /// {"file": image, "radiance": [r, g, b], "scale": s, "rotate_y": degrees}: an image (times
  /// radiance) or a constant radiance.
  void environment(JsonObject e) {
    Environment env;
    if (e.has("file")) {
      const std::string p = asset(e, "environment image");
      try {
        env = load_environment_image(p);
      } catch (const UsageError& err) {
        e.fail("file", err.what());
      }
      env.radiance = e.get_color("radiance", Vec3(1.0f));
    } else {
      env = constant_environment(e.get_color("radiance", Vec3(1.0f)));
    }
    for (int i = 0; i < 3; ++i) {
      if (!(env.radiance[i] >= 0.0f) || !std::isfinite(env.radiance[i])) e.fail("radiance", "components must be finite and >= 0");
    }
    env.scale = float(e.get_number("scale", 1.0));
    if (!(env.scale >= 0.0f) || !std::isfinite(env.scale)) e.fail("scale", "must be finite and >= 0");
    env.rotate_y_degrees = e.get_number("rotate_y", 0.0);
    if (!std::isfinite(env.rotate_y_degrees)) e.fail("rotate_y", "must be a finite angle in degrees");
    e.check_unused({"file", "radiance", "scale", "rotate_y"});
    scene.environment = std::move(env);
  }

  void parse(const nlohmann::json& j) {
    JsonObject root(j, file, "");
    if (!root.has("format")) root.fail(fmt::format("missing \"format\": \"{}\"", format_tag));
    const std::string format = root.get_string("format");
    if (format != format_tag) root.fail("format", fmt::format("unsupported format \"{}\" (expected \"{}\")", format, format_tag));
    root.get_string("name", "");
    camera(root.object("camera"));
    if (root.has("render")) render(root.object("render"));
    if (root.has("materials")) {
      JsonObject mats = root.object("materials");
      const auto& m = root.value("materials");
      for (auto it = m.begin(); it != m.end(); ++it) material(it.key(), mats.object(it.key()));
    }
    each(root, "shapes", [&](JsonObject s) { shape(std::move(s)); });
    each(root, "lights", [&](JsonObject l) { light(std::move(l)); });
    if (root.has("environment")) environment(root.object("environment"));
    root.check_unused({"format", "name", "camera", "render", "materials", "shapes", "lights", "environment"});
  }
};

/// "[json.exception.parse_error.101] parse error at line 3, column 5: ..." -> "line 3, column 5: ..."
std::string clean_parse_message(const std::string& what) {
  std::string m = what;
  const size_t close = m.find("] ");
  if (close != std::string::npos) m = m.substr(close + 2);
  const std::string prefix = "parse error at ";
  if (m.rfind(prefix, 0) == 0) m = m.substr(prefix.size());
  return m;
}

}  // namespace

Scene parse_scene_json(const std::string& text, const std::string& file, const std::string& base_dir,
                       const GltfOptions& gltf, const SceneOverrides& overrides) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw SceneError(fmt::format("{}: JSON syntax error at {}", file, clean_parse_message(e.what())));
  } catch (const nlohmann::json::exception& e) {
    throw SceneError(fmt::format("{}: {}", file, clean_parse_message(e.what())));  // e.g. a number out of range
  }
  apply_json_overrides(j, overrides, file);
  Parser p{file, base_dir, gltf, {}, {}, {}};
  p.scene.source = file;
  try {
    p.parse(j);
  } catch (const SceneError& e) {
    const std::string o = override_named_in(e.what(), overrides);
    if (o.empty()) throw;
    throw SceneError(fmt::format("{} (from --set {})", e.what(), o));
  }
  return std::move(p.scene);
}

Scene load_scene_json(const std::string& path, const GltfOptions& gltf, const SceneOverrides& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(fmt::format("{}: cannot open scene file", path));
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > (uint64_t(1) << 30)) {
    throw SceneError(fmt::format("{}: {:.1f} GiB is too large for a scene description (limit 1 GiB; put meshes in OBJ or glTF files)",
                                 path, double(bytes) / (1 << 30)));
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_scene_json(ss.str(), path, dir.empty() ? "." : dir, gltf, overrides);
}

}  // namespace lancer
