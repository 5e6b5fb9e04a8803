// Scene file dispatch by extension.
#include "lancer/io/scene_loader.h"

#include "lancer/core/error.h"
#include "lancer/io/scene_json.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

namespace lancer {

Scene load_scene(const std::string& path, const GltfOptions& gltf, const SceneOverrides& overrides) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (!std::filesystem::exists(path)) throw UsageError(fmt::format("{}: no such file", path));
  if (ext == ".json") return load_scene_json(path, gltf, overrides);
  if (ext == ".gltf" || ext == ".glb") {
    if (!overrides.empty()) throw UsageError(fmt::format("--set {}: {} is a glTF file; --set changes native (.json) scenes", overrides.front(), path));
    return load_gltf(path, gltf);
  }
  throw UsageError(fmt::format("{}: unknown scene format \"{}\" (expected .json, .gltf or .glb)", path, ext));
}

}  // namespace lancer
