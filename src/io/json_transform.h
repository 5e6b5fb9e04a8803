// Private to src/io: the "transform" key of shapes (translate / rotate / scale / matrix).
#pragma once

#include "io/json_reader.h"

namespace lancer {

/// Reads key "transform" of obj when present: an object (M = T R S, or a 4x4 row-major
/// "matrix") or an array of them applied first to last. Identity when absent.
DMat4 read_transform(JsonObject& obj, const std::string& file);

}  // namespace lancer
