// Loads lancer's OpenImageIO module on first use: $LANCER_OIIO_MODULE, else next to the lancer
// binary (build tree), else the install-relative library folder, else the build tree's copy
// (for the test, benchmark and fuzz executables, like CMake's build-tree RPATH).
#include "io/image_module.h"

#include "lancer/core/version.h"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace lancer {
namespace {
namespace fs = std::filesystem;

constexpr const char* module_file = "liblancer_oiio.so";

struct Loaded {
  const oiio::ModuleApi* api = nullptr;
  std::string tried;  // one line per place looked in, when loading failed
};

std::vector<std::string> candidates() {
  if (const char* env = std::getenv("LANCER_OIIO_MODULE"); env != nullptr && *env != 0) return {env};
  std::vector<std::string> out;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    out.push_back((exe.parent_path() / module_file).string());
    out.push_back((exe.parent_path() / LANCER_MODULE_RELATIVE_DIR / module_file).lexically_normal().string());
  }
  out.push_back(std::string(LANCER_BUILD_MODULE_DIR) + "/" + module_file);
  return out;
}

Loaded load() {
  Loaded result;
  for (const std::string& path : candidates()) {
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      result.tried += fmt::format("\n  {}: no such file", path);
      continue;
    }
    // lazy: functions of OpenImageIO's ~250 libraries are bound when first called (RTLD_NOW
    // binds them all: measured 5 % more CPU than linking OpenImageIO, lazy about the same)
    void* handle = ::dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
    if (handle == nullptr) {
      result.tried += fmt::format("\n  {}: {}", path, ::dlerror());
      continue;
    }
    using Entry = const oiio::ModuleApi* (*)();
    const auto entry = reinterpret_cast<Entry>(::dlsym(handle, lancer_oiio_module_symbol));
    const oiio::ModuleApi* api = entry != nullptr ? entry() : nullptr;
    if (api == nullptr || api->abi != oiio::module_abi || std::strcmp(api->lancer_version, version_string()) != 0) {
      result.tried += fmt::format("\n  {}: not the module of this lancer build ({} {})", path, version_string(),
                                  api != nullptr ? fmt::format("against {} abi {}", api->lancer_version, api->abi) : "no entry point");
      ::dlclose(handle);
      continue;
    }
    result.api = api;  // never unloaded: OpenImageIO keeps threads and static state
    return result;
  }
  return result;
}

}  // namespace

const oiio::ModuleApi& image_module(const std::string& for_what) {
  static const Loaded loaded = load();  // once per process, by the first caller
  if (loaded.api == nullptr) {
    throw std::runtime_error(fmt::format("{}: this format needs lancer's OpenImageIO module ({}), which cannot be loaded:{}\n"
                                         "(set LANCER_OIIO_MODULE to its path)",
                                         for_what, module_file, loaded.tried));
  }
  return *loaded.api;
}

}  // namespace lancer
