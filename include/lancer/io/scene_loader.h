// Loads any supported scene file by its extension (.json native; glTF with the glTF loader).
#pragma once

#include "lancer/io/gltf_loader.h"
#include "lancer/scene/scene.h"

#include <string>

namespace lancer {

/// Loads path (.json, .gltf, .glb); throws SceneError (bad content) or UsageError (unknown
/// extension, missing file). The glTF options apply to glTF files and to glTF shapes in JSON.
Scene load_scene(const std::string& path, const GltfOptions& gltf = {});

}  // namespace lancer
