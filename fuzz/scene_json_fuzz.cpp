// Fuzz target: the native scene parser must reject bad input with SceneError, never crash.
#include "lancer/core/error.h"
#include "lancer/core/log.h"
#include "lancer/io/scene_json.h"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lancer::set_warnings_enabled(false);
  try {
    lancer::Scene s = lancer::parse_scene_json(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json", "/nonexistent");
    (void)s.summary();
  } catch (const lancer::SceneError&) {
  } catch (const lancer::UsageError&) {
  }
  return 0;
}
