// Private to src/io: `--set key.path=value` overrides applied to a native scene's JSON before it
// is parsed (Mitsuba's -D habit), so that the parser checks the values like any others.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace lancer {

/// Sets each "a.b[2].c=value" (or "a.b.2.c=value") in j. The value is JSON when it parses as
/// JSON (4, 1.33, true, [0, 1, 0], "text"), else a string. Every step of the path but the last
/// must exist (a missing top-level "render" block is created); throws UsageError naming the
/// override and the keys that do exist.
void apply_json_overrides(nlohmann::json& j, const std::vector<std::string>& overrides, const std::string& file);

/// The override whose key path appears in an error message ("" when none): for "(from --set ...)".
std::string override_named_in(const std::string& message, const std::vector<std::string>& overrides);

}  // namespace lancer
