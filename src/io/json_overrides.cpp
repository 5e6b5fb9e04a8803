// --set overrides of native scene values.
#include "io/json_overrides.h"

#include "lancer/core/error.h"

#include <fmt/format.h>

#include <cctype>

namespace lancer {
namespace {

struct Step {
  std::string key;   // object member, or
  long index = -1;   // array element
};

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

/// "shapes[0].radius" or "shapes.0.radius" -> shapes, 0, radius
std::vector<Step> split_path(const std::string& path, const std::string& where) {
  std::vector<Step> steps;
  size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      const size_t close = path.find(']', i);
      const std::string n = close == std::string::npos ? "" : path.substr(i + 1, close - i - 1);
      if (!all_digits(n)) throw UsageError(fmt::format("{}: expected [N] with an array index", where));
      steps.push_back({"", std::stol(n)});
      i = close + 1;
      if (i < path.size() && path[i] == '.') ++i;
      continue;
    }
    const size_t end = path.find_first_of(".[", i);
    const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (key.empty()) throw UsageError(fmt::format("{}: empty key in the path", where));
    steps.push_back({key, -1});
    if (end == std::string::npos) break;
    i = path[end] == '.' ? end + 1 : end;
  }
  if (steps.empty()) throw UsageError(fmt::format("{}: expected KEY.PATH=VALUE", where));
  for (Step& s : steps) {
    if (s.index < 0 && all_digits(s.key)) s.index = std::stol(s.key), s.key.clear();  // shapes.0.radius
  }
  return steps;
}

std::string path_text(const std::vector<Step>& steps, size_t n) {
  std::string s;
  for (size_t i = 0; i < n; ++i) s += steps[i].index >= 0 ? fmt::format("[{}]", steps[i].index) : (s.empty() ? "" : ".") + steps[i].key;
  return s.empty() ? "the scene" : s;
}

std::string member_list(const nlohmann::json& obj) {
  std::string list;
  for (auto it = obj.begin(); it != obj.end(); ++it) list += (list.empty() ? "" : ", ") + it.key();
  return list.empty() ? "none" : list;
}

}  // namespace

void apply_json_overrides(nlohmann::json& j, const std::vector<std::string>& overrides, const std::string& file) {
  for (const std::string& o : overrides) {
    const std::string where = fmt::format("--set {}", o);
    const size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError(fmt::format("{}: expected KEY.PATH=VALUE", where));
    const std::string text = o.substr(eq + 1);
    if (text.empty()) throw UsageError(fmt::format("{}: no value after '='", where));
    std::vector<Step> steps = split_path(o.substr(0, eq), where);
    nlohmann::json value = nlohmann::json::parse(text, nullptr, false);
    if (value.is_discarded()) value = text;  // a bare word: a string
    nlohmann::json* cur = &j;
    for (size_t k = 0; k < steps.size(); ++k) {
      const Step& s = steps[k];
      const bool last = k + 1 == steps.size();
      if (s.index >= 0) {
        if (!cur->is_array()) throw UsageError(fmt::format("{}: {} in {} is not an array", where, path_text(steps, k), file));
        if (size_t(s.index) >= cur->size()) {
          throw UsageError(fmt::format("{}: {} in {} has {} elements", where, path_text(steps, k), file, cur->size()));
        }
        cur = &(*cur)[size_t(s.index)];
      } else {
        if (!cur->is_object()) throw UsageError(fmt::format("{}: {} in {} is not an object", where, path_text(steps, k), file));
        if (!last && !cur->contains(s.key)) {
          if (k == 0 && s.key == "render") {
            (*cur)["render"] = nlohmann::json::object();  // the optional render block
          } else {
            throw UsageError(fmt::format("{}: {} in {} has no \"{}\" (it has: {})", where, path_text(steps, k), file,
                                         s.key, member_list(*cur)));
          }
        }
        cur = &(*cur)[s.key];  // a new last key is checked by the parser like any other
      }
    }
    *cur = value;
  }
}

std::string override_named_in(const std::string& message, const std::vector<std::string>& overrides) {
  for (const std::string& o : overrides) {
    try {
      const std::vector<Step> steps = split_path(o.substr(0, o.find('=')), o);
      // the parser names values by their JSON path: "file: shapes[0].radius: ..."
      if (message.find(": " + path_text(steps, steps.size()) + ":") != std::string::npos) return o;
    } catch (const UsageError&) {
    }
  }
  return "";
}

}  // namespace lancer
