// glTF 2.0 (.gltf/.glb) scenes through tinygltf: meshes, node hierarchy, cameras, punctual
// lights and metallic-roughness materials; the mapping is documented in docs/gltf.md.
#pragma once

#include "lancer/scene/scene.h"

#include <string>
#include <vector>

namespace lancer {

struct GltfOptions {
  int scene = -1;                     // glTF scene index; -1 = the file's default scene
  std::string camera;                 // camera name or index; empty = the first camera met
  bool default_lights = true;         // add the default light rig to files with no light at all
  bool ignore_required_extensions = false;
  double shutter_open = 0.0;          // seconds: node animations are sampled over [open, close]
  double shutter_close = 0.0;         // (equal: the scene as it is at `open`)
  // KHR_lights_punctual intensities are photometric (candela, lux): lancer's radiant intensity
  // (W/sr) and irradiance (W/m^2) are them divided by this luminous efficacy, the 683 lm/W that
  // Blender's glTF exporter multiplies its Watts by (docs/gltf.md, "Light units"); 1 reads them as W.
  double lumens_per_watt = 683.0;
};

/// What a glTF file holds besides geometry, for `lancer info`.
struct GltfInfo {
  struct Camera {
    int index = 0;
    std::string name, type;  // perspective or orthographic
    double yfov_degrees = 0.0;
    std::vector<int> nodes;  // nodes that place it
  };
  struct SceneEntry {
    int index = 0;
    std::string name;
    size_t root_nodes = 0;
  };
  std::vector<Camera> cameras;
  std::vector<SceneEntry> scenes;
  int default_scene = -1;  // the file's "scene", -1 when absent (lancer renders scene 0)
  std::vector<std::string> extensions_used;      // read by lancer
  std::vector<std::string> extensions_ignored;   // listed in extensionsUsed, not read by lancer
  std::vector<std::string> extensions_required;
};

/// Reads a glTF file's cameras, scenes and extensions (no geometry is built).
GltfInfo inspect_gltf(const std::string& path);

/// Loads a glTF file as a whole scene (camera, lights, default light rig when needed).
Scene load_gltf(const std::string& path, const GltfOptions& options = {});

/// Parses a glTF document (.gltf JSON or .glb binary, told apart by the "glTF" magic) held in
/// memory; `name` names it in errors; external files resolve against base_dir.
Scene parse_gltf(const std::string& bytes, const std::string& name, const std::string& base_dir, const GltfOptions& options = {});

/// Adds a glTF file's meshes, materials and lights to `scene` under world_from_file (native
/// scenes' "gltf" shapes); cameras are ignored.
void append_gltf(Scene& scene, const std::string& path, const DMat4& world_from_file, const GltfOptions& options = {});

}  // namespace lancer
