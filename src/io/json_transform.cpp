// Transforms in the native scene format.
#include "io/json_transform.h"

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace lancer {
namespace {

DMat4 read_one(const nlohmann::json& j, const std::string& file, const std::string& path) {
  JsonObject t(j, file, path);
  DMat4 m(1.0);
  if (t.has("matrix")) {
    const auto& a = t.value("matrix");
    if (!a.is_array() || a.size() != 16) t.fail("matrix", "expected 16 numbers (row-major 4x4)");
    for (int i = 0; i < 16; ++i) {
      if (!a[i].is_number() || !std::isfinite(a[i].get<double>())) t.fail("matrix", fmt::format("element {} is not a finite number", i));
      m[i % 4][i / 4] = a[i].get<double>();  // glm is column-major
    }
    if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0) {
      t.fail("matrix", "the last row must be 0 0 0 1 (affine transforms only)");
    }
    t.check_unused({"matrix"});
  } else {
    if (t.has("translate")) m = glm::translate(m, t.get_vec3("translate"));
    if (t.has("rotate")) {
      JsonObject r = t.object("rotate");
      const DVec3 axis = r.get_vec3("axis");
      if (glm::length(axis) == 0.0) r.fail("axis", "rotation axis has zero length");
      const double degrees = r.get_number("degrees");
      r.check_unused({"axis", "degrees"});
      m = glm::rotate(m, glm::radians(degrees), glm::normalize(axis));
    }
    if (t.has("scale")) {
      const auto& s = t.value("scale");
      const DVec3 v = s.is_number() ? DVec3(s.get<double>()) : json_vec3(s, file, t.child_path("scale"));
      m = glm::scale(m, v);
    }
    t.check_unused({"translate", "rotate", "scale", "matrix"});
  }
  if (glm::determinant(glm::dmat3(m)) == 0.0 || !std::isfinite(glm::determinant(glm::dmat3(m)))) {
    throw SceneError(fmt::format("{}: {}: transform is singular or not finite", file, path));
  }
  return m;
}

}  // namespace

DMat4 read_transform(JsonObject& obj, const std::string& file) {
  if (!obj.has("transform")) return DMat4(1.0);
  const auto& j = obj.value("transform");
  const std::string path = obj.child_path("transform");
  if (!j.is_array()) return read_one(j, file, path);
  DMat4 m(1.0);
  for (size_t i = 0; i < j.size(); ++i) m = read_one(j[i], file, fmt::format("{}[{}]", path, i)) * m;
  return m;
}

}  // namespace lancer
