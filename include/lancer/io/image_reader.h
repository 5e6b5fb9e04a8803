// Reads images through OpenImageIO into float pixels with their channel names and metadata.
#pragma once

#include "lancer/core/image.h"

#include <string>

namespace lancer {

/// Reads any format OpenImageIO reads (first subimage, full data window); throws UsageError
/// naming the file when it cannot be read.
Image read_image(const std::string& path);

}  // namespace lancer
