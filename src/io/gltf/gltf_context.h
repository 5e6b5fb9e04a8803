// Private to src/io/gltf: the state shared while one glTF file is turned into scene data.
#pragma once

#include "lancer/io/gltf_loader.h"

#include "io/gltf/gltf_animation.h"

#include <tiny_gltf.h>

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace lancer::gltf {

struct Context {
  const tinygltf::Model& model;
  std::string file;
  Scene& scene;
  GltfOptions options;
  std::map<std::pair<int, bool>, int32_t> textures;      // (glTF texture, sRGB) -> Scene::textures
  std::map<int, uint32_t> materials;                     // glTF material (-1 = default) -> Scene::materials
  std::map<std::pair<int, int>, uint32_t> primitives;    // (mesh, primitive) -> Scene::meshes
  std::vector<bool> material_needs_tangents;             // by glTF material (has a normal map)
  bool camera_found = false;
  Camera camera;
  int camera_aspect_width = 0, camera_aspect_height = 0;  // image size suggested by the camera
  std::map<int, NodeAnimation> animations;                 // by node
  std::vector<double> times;                              // sample times (one when nothing moves)
};

/// The glTF extensions lancer reads (others are ignored with a warning).
extern const std::set<std::string> supported_extensions;

/// Loads a .gltf/.glb file (or, with bytes, a document in memory) with tinygltf and checks its
/// required extensions; throws SceneError naming the file.
tinygltf::Model read_model(const std::string& path, const GltfOptions& options, const std::string* bytes = nullptr,
                           const std::string& base_dir = "");

/// "file: materials[2] "Glass"" style location of a glTF element.
std::string where(const Context& c, const char* array, int index, const std::string& name);

/// The scene material for a glTF material index (-1 = the spec's default material).
uint32_t material_for(Context& c, int gltf_material);

/// The scene texture for a glTF textureInfo index, decoded as sRGB or linear; -1 when none.
int32_t texture_for(Context& c, int gltf_texture, bool srgb, const std::string& used_by);

/// A number from an extension object (JSON integers included), or fallback when absent.
double ext_number(const tinygltf::Value& obj, const char* key, double fallback);

/// The node's camera (if it is the selected one) and lights, placed by world_from_node.
void read_node_camera(Context& c, const tinygltf::Node& node, int node_index, const DMat4& world_from_node);
void read_node_light(Context& c, const tinygltf::Node& node, int node_index, const DMat4& world_from_node);

}  // namespace lancer::gltf
