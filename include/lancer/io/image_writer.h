// Writes images: EXR through OpenEXR (always linked), other formats through the OpenImageIO
// module (loaded on first use); the channels, pixel type and encoding are chosen per file.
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

/// Pixel type in the file (the image's float values are converted on writing).
enum class PixelType { UInt8, UInt16, Half, Float };

/// What a file holds and how: values are stored as they are (linear radiance, any channel), or
/// display-encoded (x 2^exposure, then the sRGB curve when `srgb`, clamped to [0, 1]).
struct OutputFormat {
  std::string format;                 // "openexr", "png", "jpeg": the file format (from the extension)
  std::vector<std::string> channels;  // written in this order (names of the image's channels)
  PixelType pixel_type = PixelType::Float;
  bool display = false;               // display encoding (exposure, sRGB, clamp); false = linear as is
  bool srgb = true;                   // display only: apply the sRGB curve
  float exposure_ev = 0.0f;           // display only
  std::string compression;            // EXR: "zip" (default), "none", "rle", "zips", "piz", "pxr24"
  /// EXR: a pixel type per written channel (empty: pixel_type for all), e.g. half colour with
  /// float render state.
  std::vector<PixelType> channel_types;
  /// Index in `channels` of the alpha channel (coverage), or -1. Display encoding leaves it
  /// linear and divides the colour by it first (PNG and the like store straight alpha).
  int alpha_channel = -1;
};

/// What a file format holds (from the extension's row).
struct FormatTraits {
  ImageKind kind = ImageKind::Display;
  const char* name = "";   // OpenImageIO's format name
  bool linear = false;     // float values as rendered (EXR, TIFF, HDR, FITS); else display-encoded integers
  bool alpha = false;      // can hold an alpha channel
  bool bits16 = false;     // display formats: can hold 16 bits per channel
};

/// The traits of path's format; throws UsageError for an unknown extension.
FormatTraits format_traits(const std::string& path);

/// The output extensions lancer writes, for messages (".exr, .png, ...").
std::string output_extensions();

/// Kind of image for path's extension (.exr; .png, .jpg, .jpeg); throws UsageError otherwise.
ImageKind image_kind_for(const std::string& path);

/// The default format of path for image: EXR every channel as 32-bit float, ZIP; TIFF, HDR and
/// FITS the first three channels as 32-bit float, linear; PNG, JPEG and the other display formats
/// the first three channels (linear RGB), display-encoded (sRGB unless encode_srgb is false), 8 bits.
OutputFormat output_format_for(const std::string& path, const Image& image, float exposure_ev = 0.0f,
                               bool encode_srgb = true);

/// Checks, before a render starts, that path can be written (extension, folder exists and is
/// writable); throws UsageError naming the problem. Formats written through the OpenImageIO
/// module load it here, so a missing module is reported (std::runtime_error) before a render.
void check_output_path(const std::string& path);

/// The temporary file being written right now ("" when none): a signal handler may unlink it.
const char* image_write_in_progress();

/// Writes image to path through a temporary file in the same folder, renamed into place, so a
/// failure never leaves a partial image under path. Metadata goes into EXR headers (int, float
/// and string attributes) and, as far as the format allows, into other files.
void write_image(const std::string& path, const Image& image, const ImageMetadata& metadata, const OutputFormat& format);

/// write_image with output_format_for(path, image, exposure_ev, encode_srgb).
void write_image(const std::string& path, const Image& image, const ImageMetadata& metadata, float exposure_ev,
                 bool encode_srgb = true);

}  // namespace lancer
