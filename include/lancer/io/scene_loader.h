// Loads any supported scene file by its extension (.json native; glTF with the glTF loader).
#pragma once

#include "lancer/io/gltf_loader.h"
#include "lancer/io/scene_json.h"
#include "lancer/scene/scene.h"

#include <string>

namespace lancer {

/// Loads path (.json, .gltf, .glb); throws SceneError (bad content) or UsageError (unknown
/// extension, missing file, overrides of a glTF file). The glTF options apply to glTF files and
/// to glTF shapes in JSON; the overrides (`--set`) to native scenes.
Scene load_scene(const std::string& path, const GltfOptions& gltf = {}, const SceneOverrides& overrides = {});

}  // namespace lancer
