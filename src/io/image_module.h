// Private to src/io: finds and loads lancer's OpenImageIO module (dlopen), once per process.
#pragma once

#include "modules/oiio/module_api.h"

#include <string>

namespace lancer {

/// The module's entry points, loading it on the first call (in that thread: a background load
/// would hold glibc's loader lock, which TBB's own dlopen of tbbmalloc then waits for); throws std::runtime_error naming `for_what`
/// (the image file or glTF image that needs it) and every place looked in when it cannot be loaded.
const oiio::ModuleApi& image_module(const std::string& for_what);

}  // namespace lancer
