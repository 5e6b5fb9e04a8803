// Private to src/io: typed access to a JSON object that names the file and JSON path in every
// error and rejects keys nobody read (pbrt's "unused parameter", Mitsuba's unreferenced props).
#pragma once

#include "lancer/core/error.h"
#include "lancer/core/math.h"

#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <vector>

namespace lancer {

class JsonObject {
 public:
  /// j must be an object (fails otherwise); path is e.g. "materials.glass".
  JsonObject(const nlohmann::json& j, std::string file, std::string path);

  const std::string& path() const { return m_path; }
  bool has(const std::string& key) const { return m_json.contains(key); }

  /// The raw value at key (marks it used); required unless has() was checked.
  const nlohmann::json& value(const std::string& key);
  JsonObject object(const std::string& key);

  std::string get_string(const std::string& key);
  std::string get_string(const std::string& key, const std::string& fallback);
  double get_number(const std::string& key);
  double get_number(const std::string& key, double fallback);
  /// An integer in [lo, hi].
  long long get_int(const std::string& key, long long fallback, long long lo, long long hi);
  bool get_bool(const std::string& key, bool fallback);
  DVec3 get_vec3(const std::string& key);
  DVec3 get_vec3(const std::string& key, const DVec3& fallback);
  /// A colour: three non-negative numbers, or one number for grey.
  Vec3 get_color(const std::string& key, const Vec3& fallback);

  /// "file: path.key: what"
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  [[noreturn]] void fail(const std::string& what) const;
  std::string child_path(const std::string& key) const;

  /// Fails on the first key that was never read, listing the accepted ones.
  void check_unused(const std::vector<std::string>& accepted) const;

 private:
  const nlohmann::json& m_json;
  std::string m_file;
  std::string m_path;
  mutable std::set<std::string> m_used;
};

/// The JSON type name for messages ("a string", "an array", ...).
std::string json_type_name(const nlohmann::json& j);

/// Reads [x, y, z] at path (numbers only, finite) or fails naming file and path.
DVec3 json_vec3(const nlohmann::json& j, const std::string& file, const std::string& path);

}  // namespace lancer
