// Asset resolution for scene files.
#include "lancer/io/asset_path.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <system_error>

namespace lancer {
namespace fs = std::filesystem;

std::string resolve_asset(const std::string& base_dir, const std::string& relative, std::vector<std::string>* tried) {
  const fs::path rel(relative);
  std::vector<fs::path> places;
  if (rel.is_absolute()) {
    places.push_back(rel);
  } else {
    places.push_back(fs::path(base_dir) / rel);
    if (const char* env = std::getenv("LANCER_ASSET_PATH")) {
      std::stringstream dirs(env);
      for (std::string dir; std::getline(dirs, dir, ':');)
        if (!dir.empty()) places.push_back(fs::path(dir) / rel);
    }
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) places.push_back(exe.parent_path() / "scenes" / rel);
  }
  for (const fs::path& p : places) {
    const std::string s = p.lexically_normal().string();
    if (tried) tried->push_back(s);
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return s;
  }
  return {};
}

}  // namespace lancer
