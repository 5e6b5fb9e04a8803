// `lancer --version`: lancer's version and commit, and the versions of the libraries it was built with.
#pragma once

#include <string>

namespace lancer::app {

/// Several lines: "lancer 0.1.0 (commit ...)", then Embree, OpenImageIO, TBB and tinygltf.
std::string version_text();

}  // namespace lancer::app
