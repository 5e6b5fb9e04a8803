// Where the files a scene refers to are found: next to the scene file, then in the folders of
// LANCER_ASSET_PATH (colon-separated), then in the scenes/ folder next to the lancer binary,
// where the build writes the meshes it generates (the knot of scenes/knot.json).
#pragma once

#include <string>
#include <vector>

namespace lancer {

/// The first existing file among the places above for `relative` (an absolute path is taken as
/// it is); empty when none exists, with the places tried in `tried`.
std::string resolve_asset(const std::string& base_dir, const std::string& relative, std::vector<std::string>* tried = nullptr);

}  // namespace lancer
