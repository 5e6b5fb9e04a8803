// Fuzz target: the glTF/glb loader (tinygltf plus lancer's accessor, material and node code).
#include "lancer/core/error.h"
#include "lancer/core/log.h"
#include "lancer/io/gltf_loader.h"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lancer::set_warnings_enabled(false);
  try {
    lancer::Scene s = lancer::parse_gltf(std::string(reinterpret_cast<const char*>(data), size), "fuzz.gltf", "/nonexistent");
    (void)s.summary();
  } catch (const lancer::SceneError&) {
  } catch (const lancer::UsageError&) {
  }
  return 0;
}
