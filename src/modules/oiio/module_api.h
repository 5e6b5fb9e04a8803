// The entry points of lancer's OpenImageIO module (liblancer_oiio.so), shared by the module and
// the loader in src/io/image_module.cpp. Both are built together by the same compiler, so C++
// types cross the boundary; `abi` and `lancer_version` guard against a module from another build.
#pragma once

#include "lancer/core/image.h"
#include "lancer/io/image_writer.h"

#include <cstddef>
#include <string>

namespace lancer::oiio {

/// Bump when ModuleApi, Image, OutputFormat or ImageMetadata change.
inline constexpr int module_abi = 2;

struct ModuleApi {
  int abi;
  const char* lancer_version;
  /// Any format OpenImageIO reads: first subimage, full data window, float pixels, attributes as text.
  bool (*read)(const std::string& path, Image& out, std::string& error);
  /// An encoded image in memory (PNG, JPEG, ...; name_hint's extension picks the reader); with
  /// srgb_to_linear, images of three or more channels get their colour channels sRGB-decoded.
  bool (*decode)(const unsigned char* bytes, size_t size, const std::string& name_hint, bool srgb_to_linear, Image& out,
                 std::string& error);
  /// Writes image as format to file (format_path's extension picks the writer).
  bool (*write)(const std::string& file, const std::string& format_path, const Image& image, const OutputFormat& format,
                const ImageMetadata& metadata, std::string& error);
};

}  // namespace lancer::oiio

/// The module's one exported symbol.
extern "C" const lancer::oiio::ModuleApi* lancer_oiio_module();
inline constexpr const char* lancer_oiio_module_symbol = "lancer_oiio_module";
