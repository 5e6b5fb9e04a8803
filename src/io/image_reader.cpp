// Image input: EXR through OpenEXR, every other format (and the few EXR files lancer's reader
// leaves to it) through the OpenImageIO module.
#include "lancer/io/image_reader.h"

#include "io/exr/exr_io.h"
#include "io/image_module.h"
#include "lancer/core/error.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace lancer {

Image read_image(const std::string& path) {
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    std::fclose(f);
  } else {
    throw UsageError(fmt::format("{}: cannot read image: {}", path, std::strerror(errno)));
  }
  if (exr::has_exr_magic(path)) {
    if (std::optional<Image> img = exr::read_exr(path)) return std::move(*img);
  }
  Image img;
  std::string error;
  if (!image_module(path).read(path, img, error)) throw UsageError(fmt::format("{}: cannot read image: {}", path, error));
  return img;
}

}  // namespace lancer
