// The native scene format (JSON, "format": "lancer-scene/1"); see docs/scene-format.md.
#pragma once

#include "lancer/io/gltf_loader.h"
#include "lancer/scene/scene.h"

#include <string>

namespace lancer {

/// Reads a scene file; throws SceneError naming the file and the line/column or JSON path.
Scene load_scene_json(const std::string& path, const GltfOptions& gltf = {});

/// Parses scene text; relative file references resolve against base_dir.
Scene parse_scene_json(const std::string& text, const std::string& file, const std::string& base_dir,
                       const GltfOptions& gltf = {});

/// The built-in default scene (scenes/cornell.json compiled into the binary).
Scene default_scene();

}  // namespace lancer
