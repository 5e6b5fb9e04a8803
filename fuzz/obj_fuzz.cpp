// Fuzz target: the OBJ reader.
#include "lancer/core/error.h"
#include "lancer/core/log.h"
#include "lancer/io/obj_reader.h"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lancer::set_warnings_enabled(false);
  try {
    (void)lancer::parse_obj(std::string(reinterpret_cast<const char*>(data), size), "fuzz.obj");
  } catch (const lancer::SceneError&) {
  }
  return 0;
}
