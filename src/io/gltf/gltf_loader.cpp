// glTF files to scenes: loading with tinygltf, required extensions, the node hierarchy and
// mesh primitives; then the camera (or a framing one) and the default light rig.
#include "lancer/io/gltf_loader.h"

#include "io/gltf/gltf_animation.h"
#include "io/gltf/gltf_context.h"
#include "io/gltf/gltf_images.h"
#include "lancer/core/error.h"
#include "lancer/core/log.h"
#include "lancer/io/environment_loader.h"

#include <fmt/format.h>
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
    "KHR_lights_punctual",        "KHR_materials_transmission",      "KHR_materials_ior",
    "KHR_materials_volume",       "KHR_materials_emissive_strength", "KHR_materials_specular",
    "KHR_texture_transform",      "KHR_mesh_quantization",           "KHR_materials_clearcoat",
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
    if (supported_extensions.count(e)) continue;
    if (e == "KHR_materials_sheen") {
      // a cloth-like rim on top of the base: without it a material renders as its base alone
      warn_once("gltf-sheen", fmt::format("{}: KHR_materials_sheen is not rendered: its materials show their base without "
                                          "the sheen layer (docs/gltf.md)", path));
      continue;
    }
    warn_once("gltf-ext-" + e, fmt::format("{}: extension {} is not supported (ignored)", path, e));
  }
  return model;
}

}  // namespace gltf

namespace {

using gltf::Context;
using gltf::Poses;
using gltf::read_model;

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
  Poses world(parent.size());
  for (size_t k = 0; k < parent.size(); ++k) world[k] = parent[k] * gltf::local_at(c, node_index, k);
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
      s.material = gltf::material_for(c, gm.primitives[pi].material);
      const bool skinned = node.skin >= 0, morphed = !gm.primitives[pi].targets.empty();
      if (skinned || morphed) {
        // one mesh for this node: its weights and joints are its own
        s.geometry = gltf::deformed_mesh(c, node_index, node.mesh, int(pi));
      } else {
        s.geometry = gltf::primitive_mesh(c, node.mesh, int(pi));
      }
      // a skinned mesh is placed by its joints alone (spec 3.7.3: the node's transform is ignored)
      s.world_from_object = skinned ? DMat4(1.0) : m;
      if (moving && !skinned) s.motion = keys_of(c, world);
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

/// MASK and BLEND materials whose coverage is 1 everywhere (factor alpha 1, no base colour
/// texture, no vertex alpha below 1 on their meshes) need no alpha test.
void opaque_when_fully_covered(Context& c) {
  std::set<uint32_t> partly;
  for (const Shape& s : c.scene.shapes) {
    if (s.kind != GeometryKind::Mesh) continue;
    for (const Vec4& col : c.scene.meshes[s.geometry].colors)
      if (col.a < 1.0f) partly.insert(s.material);
  }
  for (const auto& [index, id] : c.materials) {
    Material& m = c.scene.materials[id];
    if (index >= 0 && m.alpha_mode != AlphaMode::Opaque && m.alpha >= 1.0f && m.albedo_texture < 0 && !partly.count(id)) {
      m.alpha_mode = AlphaMode::Opaque;
    }
  }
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
  c.world_from_file = world_from_file;
  c.parents.assign(c.model.nodes.size(), -1);
  for (size_t i = 0; i < c.model.nodes.size(); ++i)
    for (int k : c.model.nodes[i].children)
      if (k >= 0 && size_t(k) < c.parents.size() && c.parents[size_t(k)] < 0) c.parents[size_t(k)] = int(i);
  c.times = {c.options.shutter_open};
  if (c.options.shutter_close > c.options.shutter_open && !c.animations.empty()) {
    c.times.clear();
    for (int k = 0; k < 9; ++k) c.times.push_back(c.options.shutter_open + (c.options.shutter_close - c.options.shutter_open) * k / 8.0);
  }
  std::vector<int> path;
  for (int r : roots) visit(c, r, Poses(c.times.size(), world_from_file), path);
  opaque_when_fully_covered(c);
}

/// A camera on the +z side of the bounding box with a 40 degree vertical field of view, framing
/// it in the image: placed here for a square image, and again by Scene::commit() for the image's
/// real size (the command line may set it after loading).
Camera framing_camera(const Scene& scene) {
  const Bounds3 b = scene.summary().bounds;
  Camera cam;
  if (b.empty()) return cam;
  cam.fov_y_degrees = 40.0f;
  frame_box(cam, b.lo, b.hi, 1.0);
  cam.frame_scene = true;
  return cam;
}

/// The default lighting for files without punctual lights (most glTF files are made for viewers
/// that light them with an environment): the built-in studio environment. Emissive surfaces do
/// not switch it off: a decal is not a light that shows the model.
void add_default_lighting(Scene& scene, const std::string& file) {
  scene.environment = studio_environment();
  warn_once("gltf-default-lights", fmt::format("{}: no KHR_lights_punctual lights: lit by lancer's built-in studio environment "
                                               "(docs/gltf.md); --no-default-lights turns it off",
                                               file));
}

}  // namespace

void append_gltf(Scene& scene, const std::string& path, const DMat4& world_from_file, const GltfOptions& options) {
  const tinygltf::Model model = read_model(path, options);
  Context c{model, path, scene, options};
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
  Context c{model, path, scene, options};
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
  if (options.default_lights && scene.lights.empty()) add_default_lighting(scene, path);
  return scene;
}

}  // namespace
}  // namespace lancer
