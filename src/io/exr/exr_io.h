// Private to src/io: EXR files through OpenEXR directly (the library OpenImageIO itself uses for
// EXR), so that EXR-only processes never load OpenImageIO.
#pragma once

#include "lancer/core/image.h"
#include "lancer/io/image_writer.h"

#include <optional>
#include <string>

namespace lancer::exr {

/// Whether the file starts with the OpenEXR magic number (false when it cannot be read).
bool has_exr_magic(const std::string& path);

/// Reads the first part like OpenImageIO's EXR reader does: data window, display window size,
/// channels in its order (per layer: R, G, B, ..., A, ..., then by name), float pixels and the
/// header's attributes as text under OpenImageIO's names. Returns nothing for files this reader
/// leaves to OpenImageIO (deep data, subsampled or integer channels); throws UsageError naming
/// the file when it cannot be read.
std::optional<Image> read_exr(const std::string& path);

/// Decodes the pixels of a scanline EXR into img (its channels, size and data window already set
/// from the header) with OpenEXR's C core; false for the files it leaves to Imf::InputFile
/// (tiled ones, DWAA/DWAB compression), std::runtime_error when the data cannot be decoded.
bool decode_scanlines(const std::string& path, Image& img);

/// Writes format.channels of image to file: float or half pixels, format.compression (ZIP by
/// default), crop windows, metadata as int, float and string attributes; throws an exception
/// (std::runtime_error or OpenEXR's) whose message says why, without the file name.
void write_exr(const std::string& file, const Image& image, const OutputFormat& format, const ImageMetadata& metadata);

/// Lets OpenEXR compress and decompress with one thread per core (once per process).
void use_all_cores();

}  // namespace lancer::exr
