// Warnings to stderr, each distinct kind printed once per process.
#pragma once

#include <string>

namespace lancer {

/// Prints "warning: <message>" once for each distinct key.
void warn_once(const std::string& key, const std::string& message);

/// Silences warnings (tests that exercise warning paths on purpose).
void set_warnings_enabled(bool enabled);

}  // namespace lancer
