// Wavefront OBJ reader: v, vt, vn and polygonal f (fan-triangulated); materials are not read.
#pragma once

#include "lancer/scene/mesh.h"

#include <string>

namespace lancer {

/// Reads path into one mesh; throws SceneError naming file and line on bad input.
TriangleMesh read_obj(const std::string& path);

/// Parses OBJ text; `file` names it in errors.
TriangleMesh parse_obj(const std::string& text, const std::string& file);

}  // namespace lancer
