// OpenImageIO output: colour conversion with ImageBufAlgo, atomic rename into place.
#include "lancer/io/image_writer.h"

#include "lancer/core/error.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace lancer {
namespace fs = std::filesystem;

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

OIIO::ImageBuf image_buffer(const Image& image) {
  OIIO::ImageSpec spec(image.width, image.height, image.channel_count(), OIIO::TypeDesc::FLOAT);
  spec.channelnames = image.channels;
  OIIO::ImageBuf buf(spec);
  buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.pixels.data());
  return buf;
}

char g_temp_path[4096] = {0};  // read by signal handlers: plain storage, set before the file exists

}  // namespace

const char* image_write_in_progress() { return g_temp_path; }

ImageKind image_kind_for(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".exr") return ImageKind::Exr;
  if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") return ImageKind::Display;
  throw UsageError(fmt::format("{}: unsupported output extension \"{}\" (use .exr, .png or .jpg)", path, ext));
}

void check_output_path(const std::string& path) {
  std::error_code ec;
  if (path.empty()) throw UsageError("an output path is empty");
  if (fs::is_directory(path, ec) || path.back() == '/') throw UsageError(fmt::format("{}: is a folder, not an image file", path));
  image_kind_for(path);
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec)) throw UsageError(fmt::format("{}: output folder \"{}\" does not exist", path, dir.string()));
  if (::access(dir.c_str(), W_OK) != 0) throw UsageError(fmt::format("{}: output folder \"{}\" is not writable", path, dir.string()));
}

void write_image(const std::string& path, const Image& image, const ImageMetadata& metadata, float exposure_ev,
                 bool encode_srgb) {
  const ImageKind kind = image_kind_for(path);
  OIIO::ImageBuf buf = image_buffer(image);
  OIIO::TypeDesc format = OIIO::TypeDesc::FLOAT;
  if (kind == ImageKind::Display) {
    const int first3[] = {0, 1, 2};
    OIIO::ImageBuf rgb = OIIO::ImageBufAlgo::channels(buf, 3, first3);
    OIIO::ImageBuf exposed = OIIO::ImageBufAlgo::mul(rgb, std::exp2(exposure_ev));
    OIIO::ImageBuf encoded = encode_srgb ? OIIO::ImageBufAlgo::colorconvert(exposed, "linear", "sRGB") : exposed;
    buf = OIIO::ImageBufAlgo::clamp(encoded, 0.0f, 1.0f);
    format = OIIO::TypeDesc::UINT8;
    if (buf.has_error()) throw std::runtime_error(fmt::format("{}: colour conversion failed: {}", path, buf.geterror()));
  }

  OIIO::ImageSpec spec(image.width, image.height, buf.nchannels(), format);
  spec.channelnames = buf.spec().channelnames;
  if (kind == ImageKind::Exr && (image.full_width > 0 || image.x != 0 || image.y != 0)) {
    // a crop: data window at (x, y), display window the full image
    spec.x = image.x;
    spec.y = image.y;
    spec.full_x = 0;
    spec.full_y = 0;
    spec.full_width = image.full_width > 0 ? image.full_width : image.width;
    spec.full_height = image.full_height > 0 ? image.full_height : image.height;
  }
  if (kind == ImageKind::Exr) spec.attribute("compression", "zip");
  spec.attribute("Software", "lancer");
  for (const auto& [key, value] : metadata) {
    if (const int* i = std::get_if<int>(&value)) spec.attribute(key, *i);
    else if (const float* f = std::get_if<float>(&value)) spec.attribute(key, *f);
    else spec.attribute(key, std::get<std::string>(value));
  }

  const fs::path target(path);
  const fs::path tmp = target.parent_path() /
                       fmt::format(".{}.tmp-{}{}", target.stem().string(), ::getpid(), target.extension().string());
  std::snprintf(g_temp_path, sizeof g_temp_path, "%s", tmp.c_str());
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    g_temp_path[0] = 0;
    throw std::runtime_error(fmt::format("{}: no image writer: {}", path, OIIO::geterror()));
  }
  bool ok = out->open(tmp.string(), spec);
  if (ok) {
    std::vector<float> pixels(size_t(image.width) * image.height * size_t(buf.nchannels()));
    buf.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, pixels.data());
    ok = out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) && out->close();
  }
  if (!ok) {
    const std::string err = out->geterror();
    std::error_code ec;
    fs::remove(tmp, ec);
    g_temp_path[0] = 0;
    throw std::runtime_error(fmt::format("{}: cannot write image: {}", path, err));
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

}  // namespace lancer
