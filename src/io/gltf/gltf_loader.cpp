// glTF files to scenes: loading with tinygltf, required extensions, the node hierarchy and
// mesh primitives; then the camera (or a framing one) and the default light rig.
#include "lancer/io/gltf_loader.h"

#include "io/gltf/gltf_accessor.h"
#include "io/gltf/gltf_animation.h"
#include "io/gltf/gltf_context.h"
#include "io/gltf/gltf_images.h"
#include "io/gltf/gltf_mesh_tangents.h"
#include "lancer/core/error.h"
#include "lancer/core/log.h"

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/matrix_decompose.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

namespace lancer {
namespace gltf {

const std::set<std::string> supported_extensions = {
    "KHR_lights_punctual",        "KHR_materials_transmission", "KHR_materials_ior",
    "KHR_materials_volume",       "KHR_materials_emissive_strength", "KHR_materials_specular",
};

tinygltf::Model read_model(const std::string& path, const GltfOptions& options, const std::string* bytes,
                           const std::string& base_dir) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(gltf::keep_encoded_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
  bool ok;
  if (bytes) {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes->data());
    ok = bytes->size() >= 4 && bytes->compare(0, 4, "glTF") == 0
             ? loader.LoadBinaryFromMemory(&model, &err, &warn, data, unsigned(bytes->size()), base_dir)
             : loader.LoadASCIIFromString(&model, &err, &warn, bytes->data(), unsigned(bytes->size()), base_dir);
  } else {
    ok = ext == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, path) : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  }
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    throw SceneError(fmt::format("{}: cannot load glTF: {}", path, err.empty() ? "unknown error" : err));
  }
  for (const std::string& e : model.extensionsRequired) {
    if (supported_extensions.count(e)) continue;
    if (!options.ignore_required_extensions) {
      throw SceneError(fmt::format("{}: extensionsRequired lists \"{}\", which lancer does not support "
                                   "(--ignore-required-extensions renders anyway)", path, e));
    }
    warn_once("gltf-required-" + e, fmt::format("{}: ignoring required extension {}", path, e));
  }
  for (const std::string& e : model.extensionsUsed) {
    if (!supported_extensions.count(e)) warn_once("gltf-ext-" + e, fmt::format("{}: extension {} is not supported (ignored)", path, e));
  }
  return model;
}

}  // namespace gltf

namespace {

using gltf::Context;
using gltf::read_model;

DMat4 node_transform(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    DMat4 m;
    for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = n.matrix[size_t(i)];  // glTF is column-major too
    return m;
  }
  DMat4 m(1.0);
  if (n.translation.size() == 3) m = glm::translate(m, DVec3(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4) m *= glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
  if (n.scale.size() == 3) m = glm::scale(m, DVec3(n.scale[0], n.scale[1], n.scale[2]));
  return m;
}

uint32_t primitive_mesh(Context& c, int mesh_index, int prim_index) {
  const auto key = std::make_pair(mesh_index, prim_index);
  if (auto it = c.primitives.find(key); it != c.primitives.end()) return it->second;
  const tinygltf::Mesh& gm = c.model.meshes[size_t(mesh_index)];
  const tinygltf::Primitive& p = gm.primitives[size_t(prim_index)];
  const std::string at = fmt::format("{}, primitive {}", gltf::where(c, "meshes", mesh_index, gm.name), prim_index);
  auto attribute = [&](const char* name) {
    const auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
  };
  if (attribute("POSITION") < 0) throw SceneError(at + ": no POSITION attribute");
  TriangleMesh mesh;
  mesh.name = gm.name;
  const std::vector<float> pos = gltf::read_floats(c.model, attribute("POSITION"), 3, c.file);
  for (size_t i = 0; i + 2 < pos.size(); i += 3) mesh.positions.emplace_back(pos[i], pos[i + 1], pos[i + 2]);
  const size_t nv = mesh.positions.size();
  auto same_count = [&](size_t n, const char* name) {
    if (n != nv) throw SceneError(fmt::format("{}: {} has {} elements, POSITION has {}", at, name, n, nv));
  };
  if (attribute("NORMAL") >= 0) {
    const std::vector<float> n = gltf::read_floats(c.model, attribute("NORMAL"), 3, c.file);
    same_count(n.size() / 3, "NORMAL");
    for (size_t i = 0; i + 2 < n.size(); i += 3) mesh.normals.emplace_back(n[i], n[i + 1], n[i + 2]);
  }
  if (attribute("TEXCOORD_0") >= 0) {
    const std::vector<float> t = gltf::read_floats(c.model, attribute("TEXCOORD_0"), 2, c.file);
    same_count(t.size() / 2, "TEXCOORD_0");
    for (size_t i = 0; i + 1 < t.size(); i += 2) mesh.uvs.emplace_back(t[i], t[i + 1]);
  }
  if (p.indices >= 0) {
    mesh.indices = gltf::read_indices(c.model, p.indices, c.file);
    for (size_t i = 0; i < mesh.indices.size(); ++i) {
      if (mesh.indices[i] >= nv) {
        throw SceneError(fmt::format("{}: index {} (element {} of accessors[{}]) is past the vertex count {}", at,
                                     mesh.indices[i], i, p.indices, nv));
      }
    }
  } else {
    for (uint32_t i = 0; i < nv; ++i) mesh.indices.push_back(i);
  }
  mesh.indices.resize(mesh.indices.size() / 3 * 3);
  const uint32_t material = gltf::material_for(c, p.material);
  if (c.scene.materials[material].normal_texture >= 0) {
    if (attribute("TANGENT") >= 0) {
      const std::vector<float> t = gltf::read_floats(c.model, attribute("TANGENT"), 4, c.file);
      same_count(t.size() / 4, "TANGENT");
      for (size_t i = 0; i + 3 < t.size(); i += 4) mesh.tangents.emplace_back(t[i], t[i + 1], t[i + 2], t[i + 3] < 0 ? -1.0f : 1.0f);
    } else {
      gltf::generate_tangents(mesh);
    }
  }
  const uint32_t id = uint32_t(c.scene.meshes.size());
  c.scene.meshes.push_back(std::move(mesh));
  c.primitives[key] = id;
  return id;
}

/// World transforms of a node at every sample time; the first is the shutter-open pose.
using Poses = std::vector<DMat4>;

std::vector<TransformKey> keys_of(const Context& c, const Poses& world) {
  std::vector<TransformKey> keys;
  for (size_t k = 0; k < world.size(); ++k) {
    TransformKey key;
    key.time = c.times[k];
    DVec3 skew;
    glm::dvec4 perspective;
    glm::decompose(world[k], key.scale, key.rotation, key.translation, skew, perspective);
    keys.push_back(key);
  }
  return keys;
}

void visit(Context& c, int node_index, const Poses& parent, std::vector<int>& path) {
  if (node_index < 0 || size_t(node_index) >= c.model.nodes.size()) {
    throw SceneError(fmt::format("{}: node {} does not exist", c.file, node_index));
  }
  if (std::find(path.begin(), path.end(), node_index) != path.end()) {
    throw SceneError(fmt::format("{}: the node hierarchy has a cycle", gltf::where(c, "nodes", node_index, c.model.nodes[size_t(node_index)].name)));
  }
  const tinygltf::Node& node = c.model.nodes[size_t(node_index)];
  const auto anim = c.animations.find(node_index);
  Poses world(parent.size());
  for (size_t k = 0; k < parent.size(); ++k) {
    world[k] = parent[k] * (anim == c.animations.end() ? node_transform(node) : gltf::animated_local(node, anim->second, c.times[k]));
  }
  const bool moving = std::any_of(world.begin(), world.end(), [&](const DMat4& w) { return w != world[0]; });
  const DMat4& m = world[0];
  for (int i = 0; i < 16; ++i) {
    if (!std::isfinite(m[i / 4][i % 4])) throw SceneError(gltf::where(c, "nodes", node_index, node.name) + ": transform is not finite");
  }
  if (node.mesh >= 0) {
    if (size_t(node.mesh) >= c.model.meshes.size()) {
      throw SceneError(fmt::format("{}: mesh {} does not exist", gltf::where(c, "nodes", node_index, node.name), node.mesh));
    }
    const tinygltf::Mesh& gm = c.model.meshes[size_t(node.mesh)];
    for (size_t pi = 0; pi < gm.primitives.size(); ++pi) {
      const int mode = gm.primitives[pi].mode;
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != -1) {
        warn_once("gltf-mode", fmt::format("{}: primitives of mode {} (not TRIANGLES) are skipped", c.file, mode));
        continue;
      }
      Shape s;
      s.name = node.name.empty() ? gm.name : node.name;
      s.geometry = primitive_mesh(c, node.mesh, int(pi));
      s.material = gltf::material_for(c, gm.primitives[pi].material);
      s.world_from_object = m;
      if (moving) s.motion = keys_of(c, world);
      c.scene.shapes.push_back(s);
    }
  }
  const bool had_camera = c.camera_found;
  gltf::read_node_camera(c, node, node_index, m);
  if (moving && !had_camera && c.camera_found) {
    // an animated camera: its poses over the shutter
    for (size_t k = 0; k < world.size(); ++k) {
      const DVec3 p(world[k] * glm::dvec4(0, 0, 0, 1));
      c.camera.motion.push_back({c.times[k], p, p + glm::normalize(DVec3(world[k] * glm::dvec4(0, 0, -1, 0))),
                                 glm::normalize(DVec3(world[k] * glm::dvec4(0, 1, 0, 0)))});
    }
  }
  gltf::read_node_light(c, node, node_index, m);
  path.push_back(node_index);
  for (int child : node.children) visit(c, child, world, path);
  path.pop_back();
}

void read_nodes(Context& c, const DMat4& world_from_file) {
  std::vector<int> roots;
  int scene = c.options.scene >= 0 ? c.options.scene : std::max(0, c.model.defaultScene);
  if (!c.model.scenes.empty()) {
    if (size_t(scene) >= c.model.scenes.size()) {
      throw SceneError(fmt::format("{}: --scene {}: the file has {} scenes", c.file, scene, c.model.scenes.size()));
    }
    roots = c.model.scenes[size_t(scene)].nodes;
  } else {
    // no scenes: every node that is nobody's child
    std::vector<bool> child(c.model.nodes.size(), false);
    for (const auto& n : c.model.nodes)
      for (int k : n.children)
        if (k >= 0 && size_t(k) < child.size()) child[size_t(k)] = true;
    for (size_t i = 0; i < child.size(); ++i)
      if (!child[i]) roots.push_back(int(i));
  }
  c.animations = gltf::read_animations(c.model, c.file);
  c.times = {c.options.shutter_open};
  if (c.options.shutter_close > c.options.shutter_open && !c.animations.empty()) {
    c.times.clear();
    for (int k = 0; k < 9; ++k) c.times.push_back(c.options.shutter_open + (c.options.shutter_close - c.options.shutter_open) * k / 8.0);
  }
  std::vector<int> path;
  for (int r : roots) visit(c, r, Poses(c.times.size(), world_from_file), path);
}

/// A camera on the +z side of the bounding box, framing it with a 40 degree field of view.
Camera framing_camera(const Scene& scene) {
  const Bounds3 b = scene.summary().bounds;
  Camera cam;
  if (b.empty()) return cam;
  const DVec3 centre = 0.5 * (b.lo + b.hi);
  const double radius = std::max(0.5 * glm::length(b.hi - b.lo), 1e-6);
  const double distance = radius / std::sin(glm::radians(20.0)) * 1.05;
  cam.position = centre + DVec3(0.0, 0.0, distance);
  cam.look_at = centre;
  cam.fov_y_degrees = 40.0f;
  return cam;
}

/// The default light rig for files without lights: a key light from above-left of the camera,
/// a dimmer fill from the camera, and a dim constant background.
void add_default_lights(Scene& scene, const std::string& file) {
  const DVec3 forward = glm::normalize(scene.camera.look_at - scene.camera.position);
  const DVec3 right = glm::normalize(glm::cross(forward, scene.camera.up));
  const DVec3 up = glm::cross(right, forward);
  Light key;
  key.name = "default key";
  key.kind = LightKind::Directional;
  key.direction = glm::normalize(forward - 0.8 * up + 0.6 * right);
  key.intensity = Rgb(2.5f);
  Light fill;
  fill.name = "default fill";
  fill.kind = LightKind::Directional;
  fill.direction = forward;
  fill.intensity = Rgb(0.6f);
  scene.lights.push_back(key);
  scene.lights.push_back(fill);
  scene.render.background = Rgb(0.18f);
  warn_once("gltf-default-lights", fmt::format("{}: no lights and no emissive surfaces: added the default light rig "
                                               "(key and fill directional lights, background 0.18); --no-default-lights turns it off",
                                               file));
}

bool has_emitters(const Scene& scene) {
  for (const Shape& s : scene.shapes)
    if (scene.materials[s.material].emits()) return true;
  return false;
}

}  // namespace

void append_gltf(Scene& scene, const std::string& path, const DMat4& world_from_file, const GltfOptions& options) {
  const tinygltf::Model model = read_model(path, options);
  Context c{model, path, scene, options, {}, {}, {}, {}, false, {}, 0, 0, {}, {}};
  read_nodes(c, world_from_file);
}

namespace {

Scene build_scene(const tinygltf::Model& model, const std::string& path, const GltfOptions& options);

}  // namespace

Scene load_gltf(const std::string& path, const GltfOptions& options) { return build_scene(read_model(path, options), path, options); }

Scene parse_gltf(const std::string& bytes, const std::string& name, const std::string& base_dir, const GltfOptions& options) {
  return build_scene(read_model(name, options, &bytes, base_dir), name, options);
}

namespace {

Scene build_scene(const tinygltf::Model& model, const std::string& path, const GltfOptions& options) {
  Scene scene;
  scene.source = path;
  Context c{model, path, scene, options, {}, {}, {}, {}, false, {}, 0, 0, {}, {}};
  scene.render.shutter_open = options.shutter_open;
  scene.render.shutter_close = options.shutter_close;
  read_nodes(c, DMat4(1.0));
  if (scene.shapes.empty()) throw SceneError(fmt::format("{}: the scene has no triangle meshes", path));
  if (!options.camera.empty() && !c.camera_found) {
    std::string list;
    for (size_t i = 0; i < model.cameras.size(); ++i) list += fmt::format("{}{} \"{}\"", i ? ", " : "", i, model.cameras[i].name);
    throw UsageError(fmt::format("{}: --camera {}: no camera with that name or index in the scene (cameras: {}; "
                                 "`lancer info` lists them with the nodes that place them)",
                                 path, options.camera, list.empty() ? "none" : list));
  }
  if (c.camera_found) {
    scene.camera = c.camera;
    if (c.camera_aspect_height > 0) {
      scene.render.width = c.camera_aspect_width;
      scene.render.height = c.camera_aspect_height;
    }
  } else {
    scene.camera = framing_camera(scene);
  }
  if (options.default_lights && scene.lights.empty() && !has_emitters(scene)) add_default_lights(scene, path);
  return scene;
}

}  // namespace
}  // namespace lancer
