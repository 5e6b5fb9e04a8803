// Loads any supported scene file by its extension (.json native; glTF with the glTF loader).
#pragma once

#include "lancer/scene/scene.h"

#include <string>

namespace lancer {

/// Loads path; throws SceneError (bad content) or UsageError (unknown extension, missing file).
Scene load_scene(const std::string& path);

}  // namespace lancer
