// Writes a film through OpenImageIO: EXR as linear float data, PNG/JPEG as display sRGB.
#pragma once

#include "lancer/core/image.h"

#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace lancer {

using MetadataValue = std::variant<int, float, std::string>;
using ImageMetadata = std::vector<std::pair<std::string, MetadataValue>>;

enum class ImageKind { Exr, Display };

/// Kind of image for path's extension (.exr; .png, .jpg, .jpeg); throws UsageError otherwise.
ImageKind image_kind_for(const std::string& path);

/// Checks, before a render starts, that path can be written (extension, folder exists and is
/// writable); throws UsageError naming the problem.
void check_output_path(const std::string& path);

/// The temporary file being written right now ("" when none): a signal handler may unlink it.
const char* image_write_in_progress();

/// Writes image to path through a temporary file in the same folder, renamed into place, so a
/// failure never leaves a partial image under path. EXR: every channel, 32-bit float, ZIP, with
/// metadata. PNG/JPEG: the first three channels (linear RGB) x 2^exposure_ev, sRGB-encoded
/// (or taken as already display-referred when encode_srgb is false), clamped, 8 bits.
void write_image(const std::string& path, const Image& image, const ImageMetadata& metadata, float exposure_ev,
                 bool encode_srgb = true);

}  // namespace lancer
