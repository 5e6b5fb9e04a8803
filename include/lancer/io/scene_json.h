// The native scene format (JSON, "format": "lancer-scene/1"); see docs/scene-format.md.
#pragma once

#include "lancer/io/gltf_loader.h"
#include "lancer/scene/scene.h"

#include <string>
#include <vector>

namespace lancer {

/// Value overrides "key.path=value" (`--set`), applied to the JSON before it is parsed.
using SceneOverrides = std::vector<std::string>;

/// Reads a scene file; throws SceneError naming the file and the line/column or JSON path.
Scene load_scene_json(const std::string& path, const GltfOptions& gltf = {}, const SceneOverrides& overrides = {});

/// Parses scene text; relative file references resolve against base_dir.
Scene parse_scene_json(const std::string& text, const std::string& file, const std::string& base_dir,
                       const GltfOptions& gltf = {}, const SceneOverrides& overrides = {});

/// The built-in default scene (scenes/cornell.json compiled into the binary).
Scene default_scene(const SceneOverrides& overrides = {});

}  // namespace lancer
