// Reads images into float pixels with their channel names and metadata: EXR through OpenEXR,
// other formats through the OpenImageIO module.
#pragma once

#include "lancer/core/image.h"

#include <string>

namespace lancer {

/// Reads any format OpenImageIO reads (first subimage, full data window; channel order and
/// attribute names as OpenImageIO gives them, floats as round-trip text); throws UsageError
/// naming the file when it cannot be read, std::runtime_error when the format needs the
/// OpenImageIO module and it cannot be loaded.
Image read_image(const std::string& path);

}  // namespace lancer
