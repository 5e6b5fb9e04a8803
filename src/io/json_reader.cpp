// JsonObject: checked, path-tracking access to the scene file's JSON.
#include "io/json_reader.h"

#include <fmt/format.h>

#include <cmath>

namespace lancer {

std::string json_type_name(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::object: return "an object";
    case nlohmann::json::value_t::array: return "an array";
    case nlohmann::json::value_t::string: return "a string";
    case nlohmann::json::value_t::boolean: return "a boolean";
    default: return "a number";
  }
}

DVec3 json_vec3(const nlohmann::json& j, const std::string& file, const std::string& path) {
  if (!j.is_array() || j.size() != 3) {
    throw SceneError(fmt::format("{}: {}: expected an array of 3 numbers, got {}", file, path,
                                 j.is_array() ? fmt::format("{} elements", j.size()) : json_type_name(j)));
  }
  DVec3 v;
  for (int i = 0; i < 3; ++i) {
    if (!j[i].is_number()) {
      throw SceneError(fmt::format("{}: {}[{}]: expected a number, got {}", file, path, i, json_type_name(j[i])));
    }
    v[i] = j[i].get<double>();
    if (!std::isfinite(v[i])) throw SceneError(fmt::format("{}: {}[{}]: not a finite number", file, path, i));
  }
  return v;
}

JsonObject::JsonObject(const nlohmann::json& j, std::string file, std::string path)
    : m_json(j), m_file(std::move(file)), m_path(std::move(path)) {
  if (!m_json.is_object()) fail(fmt::format("expected an object, got {}", json_type_name(m_json)));
}

std::string JsonObject::child_path(const std::string& key) const {
  return m_path.empty() ? key : m_path + "." + key;
}

void JsonObject::fail(const std::string& key, const std::string& what) const {
  throw SceneError(fmt::format("{}: {}: {}", m_file, child_path(key), what));
}

void JsonObject::fail(const std::string& what) const {
  throw SceneError(m_path.empty() ? fmt::format("{}: {}", m_file, what)
                                  : fmt::format("{}: {}: {}", m_file, m_path, what));
}

const nlohmann::json& JsonObject::value(const std::string& key) {
  auto it = m_json.find(key);
  if (it == m_json.end()) fail(fmt::format("missing required key \"{}\"", key));
  m_used.insert(key);
  return *it;
}

JsonObject JsonObject::object(const std::string& key) { return JsonObject(value(key), m_file, child_path(key)); }

std::string JsonObject::get_string(const std::string& key) {
  const auto& v = value(key);
  if (!v.is_string()) fail(key, fmt::format("expected a string, got {}", json_type_name(v)));
  return v.get<std::string>();
}

std::string JsonObject::get_string(const std::string& key, const std::string& fallback) {
  return has(key) ? get_string(key) : fallback;
}

double JsonObject::get_number(const std::string& key) {
  const auto& v = value(key);
  if (!v.is_number()) fail(key, fmt::format("expected a number, got {}", json_type_name(v)));
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(key, "not a finite number");
  return d;
}

double JsonObject::get_number(const std::string& key, double fallback) {
  return has(key) ? get_number(key) : fallback;
}

long long JsonObject::get_int(const std::string& key, long long fallback, long long lo, long long hi) {
  if (!has(key)) return fallback;
  const auto& v = value(key);
  if (!v.is_number_integer()) fail(key, fmt::format("expected an integer, got {}", v.is_number() ? v.dump() : json_type_name(v)));
  const long long i = v.get<long long>();
  if (i < lo || i > hi) fail(key, fmt::format("{} is out of range (expected {} to {})", i, lo, hi));
  return i;
}

bool JsonObject::get_bool(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  const auto& v = value(key);
  if (!v.is_boolean()) fail(key, fmt::format("expected true or false, got {}", json_type_name(v)));
  return v.get<bool>();
}

DVec3 JsonObject::get_vec3(const std::string& key) { return json_vec3(value(key), m_file, child_path(key)); }

DVec3 JsonObject::get_vec3(const std::string& key, const DVec3& fallback) {
  return has(key) ? get_vec3(key) : fallback;
}

Vec3 JsonObject::get_color(const std::string& key, const Vec3& fallback) {
  if (!has(key)) return fallback;
  const auto& v = value(key);
  DVec3 c;
  if (v.is_number()) {
    c = DVec3(v.get<double>());
  } else {
    c = json_vec3(v, m_file, child_path(key));
  }
  for (int i = 0; i < 3; ++i) {
    if (!(c[i] >= 0.0) || !std::isfinite(c[i])) fail(key, "colour components must be finite and >= 0");
  }
  return Vec3(c);
}

void JsonObject::check_unused(const std::vector<std::string>& accepted) const {
  for (auto it = m_json.begin(); it != m_json.end(); ++it) {
    if (m_used.count(it.key())) continue;
    std::string list;
    for (const auto& a : accepted) list += (list.empty() ? "" : ", ") + a;
    fail(it.key(), fmt::format("unknown key (expected one of: {})", list));
  }
}

}  // namespace lancer
