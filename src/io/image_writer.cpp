// Image output: the format table, checks before a render, and the atomic temp-file-and-rename
// around the EXR writer (OpenEXR) and the OpenImageIO module (every other format).
#include "lancer/io/image_writer.h"

#include "io/exr/exr_io.h"
#include "io/image_module.h"
#include "lancer/core/error.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace lancer {
namespace fs = std::filesystem;

namespace {

/// One row per output extension; a new format (.tif, .hdr, ...) is a new row, written through
/// the OpenImageIO module unless `native`.
struct FileFormat {
  const char* extension;
  const char* format;
  ImageKind kind;
  bool native;  // lancer's own EXR path (no OpenImageIO)
  bool linear;  // float values as rendered; else display-encoded integers
  bool alpha;   // holds an alpha channel
  bool bits16;  // display formats: holds 16 bits per channel
};
// every format OpenImageIO 2.4 writes to a file, but its terminal, null and zfile outputs and
// JPEG 2000 (Debian 12's build writes files no reader takes, oiiotool's own included)
constexpr FileFormat file_formats[] = {
    {".exr", "openexr", ImageKind::Exr, true, true, true, false},
    {".png", "png", ImageKind::Display, false, false, true, true},
    {".jpg", "jpeg", ImageKind::Display, false, false, false, false},
    {".jpeg", "jpeg", ImageKind::Display, false, false, false, false},
    {".tif", "tiff", ImageKind::Display, false, true, true, true},
    {".tiff", "tiff", ImageKind::Display, false, true, true, true},
    {".hdr", "hdr", ImageKind::Display, false, true, false, false},
    {".fits", "fits", ImageKind::Display, false, true, false, false},
    {".bmp", "bmp", ImageKind::Display, false, false, false, false},
    {".tga", "targa", ImageKind::Display, false, false, true, false},
    {".webp", "webp", ImageKind::Display, false, false, true, false},
    {".ppm", "pnm", ImageKind::Display, false, false, false, true},
    {".pnm", "pnm", ImageKind::Display, false, false, false, true},
    {".sgi", "sgi", ImageKind::Display, false, false, true, true},
    {".rgb", "sgi", ImageKind::Display, false, false, true, true},
    {".dpx", "dpx", ImageKind::Display, false, false, true, true},
    {".iff", "iff", ImageKind::Display, false, false, true, true},
    {".rla", "rla", ImageKind::Display, false, false, true, true},
    {".gif", "gif", ImageKind::Display, false, false, false, false},
};

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

const FileFormat& file_format(const std::string& path) {
  const std::string ext = lower_extension(path);
  for (const FileFormat& f : file_formats)
    if (ext == f.extension) return f;
  throw UsageError(fmt::format("{}: unsupported output extension \"{}\" (lancer writes {})", path, ext, output_extensions()));
}

char g_temp_path[4096] = {0};  // read by signal handlers: plain storage, set before the file exists

}  // namespace

const char* image_write_in_progress() { return g_temp_path; }

ImageKind image_kind_for(const std::string& path) { return file_format(path).kind; }

FormatTraits format_traits(const std::string& path) {
  const FileFormat& f = file_format(path);
  return {f.kind, f.format, f.linear, f.alpha, f.bits16};
}

std::string output_extensions() {
  std::string s;
  for (const FileFormat& f : file_formats) s += (s.empty() ? "" : ", ") + std::string(f.extension);
  return s;
}

OutputFormat output_format_for(const std::string& path, const Image& image, float exposure_ev, bool encode_srgb) {
  const FileFormat& f = file_format(path);
  OutputFormat out;
  out.format = f.format;
  if (f.kind == ImageKind::Exr) {
    out.channels = image.channels;
    out.pixel_type = PixelType::Float;
    out.compression = "zip";
  } else if (f.linear) {
    out.channels.assign(image.channels.begin(), image.channels.begin() + std::min<ptrdiff_t>(3, image.channel_count()));
    out.pixel_type = PixelType::Float;
  } else {
    out.channels.assign(image.channels.begin(), image.channels.begin() + std::min<ptrdiff_t>(3, image.channel_count()));
    out.pixel_type = PixelType::UInt8;
    out.display = true;
    out.srgb = encode_srgb;
    out.exposure_ev = exposure_ev;
  }
  return out;
}

void check_output_path(const std::string& path) {
  std::error_code ec;
  if (path.empty()) throw UsageError("an output path is empty");
  if (fs::is_directory(path, ec) || path.back() == '/') throw UsageError(fmt::format("{}: is a folder, not an image file", path));
  const FileFormat& f = file_format(path);
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec)) throw UsageError(fmt::format("{}: output folder \"{}\" does not exist", path, dir.string()));
  if (::access(dir.c_str(), W_OK) != 0) throw UsageError(fmt::format("{}: output folder \"{}\" is not writable", path, dir.string()));
  if (!f.native) image_module(path);  // load it now: a missing module fails before the render, not after
}

void write_image(const std::string& path, const Image& image, const ImageMetadata& metadata, const OutputFormat& format) {
  const FileFormat& f = file_format(path);
  const oiio::ModuleApi* module = f.native ? nullptr : &image_module(path);  // before any file exists

  const fs::path target(path);
  const fs::path tmp = target.parent_path() /
                       fmt::format(".{}.tmp-{}{}", target.stem().string(), ::getpid(), target.extension().string());
  std::snprintf(g_temp_path, sizeof g_temp_path, "%s", tmp.c_str());
  auto discard = [&] {
    std::error_code ec;
    fs::remove(tmp, ec);
    g_temp_path[0] = 0;
  };
  try {
    std::string error;
    if (module == nullptr) exr::write_exr(tmp.string(), image, format, metadata);
    else if (!module->write(tmp.string(), path, image, format, metadata, error)) throw std::runtime_error(error);
  } catch (const std::exception& e) {
    discard();
    throw std::runtime_error(fmt::format("{}: cannot write image: {}", path, e.what()));
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  g_temp_path[0] = 0;
  if (ec) {
    std::error_code ignored;  // the rename's error is the one to report
    fs::remove(tmp, ignored);
    throw std::runtime_error(fmt::format("{}: cannot move the image into place: {}", path, ec.message()));
  }
}

void write_image(const std::string& path, const Image& image, const ImageMetadata& metadata, float exposure_ev,
                 bool encode_srgb) {
  write_image(path, image, metadata, output_format_for(path, image, exposure_ev, encode_srgb));
}

}  // namespace lancer
