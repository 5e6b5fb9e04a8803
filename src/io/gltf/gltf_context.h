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
  Context(const tinygltf::Model& m, std::string f, Scene& s, GltfOptions o)
      : model(m), file(std::move(f)), scene(s), options(std::move(o)) {}
  const tinygltf::Model& model;
  std::string file;
  Scene& scene;
  GltfOptions options;
  std::map<std::pair<int, bool>, int32_t> textures;      // (glTF texture, sRGB) -> Scene::textures
  std::map<int, uint32_t> materials;                     // glTF material (-1 = default) -> Scene::materials
  std::map<std::pair<int, int>, uint32_t> primitives;    // (mesh, primitive) -> Scene::meshes (not deformed)
  std::map<int, std::vector<int>> material_texcoords;    // glTF material -> the TEXCOORD_n read into uvs, uvs1
  bool camera_found = false;
  Camera camera;
  int camera_aspect_width = 0, camera_aspect_height = 0;  // image size suggested by the camera
  std::map<int, NodeAnimation> animations;                 // by node
  std::vector<double> times;                              // sample times (one when nothing moves)
  DMat4 world_from_file{1.0};
  std::vector<int> parents;                               // by node: its parent, -1 for roots
  std::map<int, std::vector<DMat4>> world_poses;          // by node: world transform at each sample time
};

/// The glTF extensions lancer reads (others are ignored with a warning).
extern const std::set<std::string> supported_extensions;

/// Loads a .gltf/.glb file (or, with bytes, a document in memory) with tinygltf and checks its
/// required extensions; throws SceneError naming the file.
tinygltf::Model read_model(const std::string& path, const GltfOptions& options, const std::string* bytes = nullptr,
                           const std::string& base_dir = "");

/// World transforms of a node at every sample time; the first is the shutter-open pose.
using Poses = std::vector<DMat4>;

/// "file: materials[2] "Glass"" style location of a glTF element.
std::string where(const Context& c, const char* array, int index, const std::string& name);

/// The scene material for a glTF material index (-1 = the spec's default material).
uint32_t material_for(Context& c, int gltf_material);

/// The scene texture for a glTF textureInfo index, decoded as sRGB or linear; -1 when none.
int32_t texture_for(Context& c, int gltf_texture, bool srgb, const std::string& used_by);

/// The node's local transform at sample time k (its animation, else its matrix or TRS).
DMat4 local_at(const Context& c, int node, size_t k);

/// The node's world poses, found through its parents (any node, in the scene or not); memoised.
const Poses& world_poses(Context& c, int node);

/// The scene mesh of a glTF primitive that is neither skinned nor morphed (shared by its nodes).
uint32_t primitive_mesh(Context& c, int mesh, int primitive);

/// The scene mesh of a skinned and/or morphed primitive on one node: its vertices at every
/// sample time (motion_positions when they move); skinned vertices are in world space.
uint32_t deformed_mesh(Context& c, int node, int mesh, int primitive);

/// A number from an extension object (JSON integers included), or fallback when absent.
double ext_number(const tinygltf::Value& obj, const char* key, double fallback);

/// The node's camera (if it is the selected one) and lights, placed by world_from_node.
void read_node_camera(Context& c, const tinygltf::Node& node, int node_index, const DMat4& world_from_node);
void read_node_light(Context& c, const tinygltf::Node& node, int node_index, const DMat4& world_from_node);

}  // namespace lancer::gltf
