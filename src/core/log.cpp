// Once-per-kind warnings, thread-safe.
#include "lancer/core/log.h"

#include <cstdio>
#include <mutex>
#include <set>

namespace lancer {
namespace {
std::mutex g_mutex;
std::set<std::string> g_seen;
bool g_enabled = true;
}  // namespace

void warn_once(const std::string& key, const std::string& message) {
  std::lock_guard lock(g_mutex);
  if (!g_enabled || !g_seen.insert(key).second) return;
  std::fprintf(stderr, "warning: %s\n", message.c_str());
}

void set_warnings_enabled(bool enabled) {
  std::lock_guard lock(g_mutex);
  g_enabled = enabled;
}

}  // namespace lancer
