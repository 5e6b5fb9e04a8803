// EXR output through OpenEXR: the header OpenImageIO wrote for lancer (windows, ZIP level 4,
// int/float/string attributes under their own names), float or half channels.
#include "io/exr/exr_io.h"

#include <ImfChannelList.h>
#include <ImfFloatAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <ImfThreading.h>
#include <fmt/format.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace lancer::exr {
namespace {

Imf::Compression compression_of(const std::string& name) {
  if (name.empty() || name == "zip") return Imf::ZIP_COMPRESSION;
  if (name == "none") return Imf::NO_COMPRESSION;
  if (name == "rle") return Imf::RLE_COMPRESSION;
  if (name == "zips") return Imf::ZIPS_COMPRESSION;
  if (name == "piz") return Imf::PIZ_COMPRESSION;
  if (name == "pxr24") return Imf::PXR24_COMPRESSION;
  throw std::runtime_error(fmt::format("unknown EXR compression \"{}\"", name));
}

/// The type channel c of format is written in.
PixelType channel_type(const OutputFormat& format, size_t c) {
  return c < format.channel_types.size() ? format.channel_types[c] : format.pixel_type;
}

Imf::Header header_for(const Image& image, const OutputFormat& format, const ImageMetadata& metadata) {
  const Imath::Box2i data({image.x, image.y}, {image.x + image.width - 1, image.y + image.height - 1});
  Imath::Box2i display({0, 0}, {image.width - 1, image.height - 1});
  if (image.full_width > 0 || image.x != 0 || image.y != 0) {
    // a crop: data window at (x, y), display window the full image
    display.max.x = (image.full_width > 0 ? image.full_width : image.width) - 1;
    display.max.y = (image.full_height > 0 ? image.full_height : image.height) - 1;
  }
  Imf::Header header(display, data);
  header.compression() = compression_of(format.compression);
  header.zipCompressionLevel() = 4;  // OpenImageIO's default, which wrote lancer's EXRs before
  for (size_t c = 0; c < format.channels.size(); ++c) {
    header.channels().insert(format.channels[c], Imf::Channel(channel_type(format, c) == PixelType::Half ? Imf::HALF : Imf::FLOAT));
  }
  header.insert("Software", Imf::StringAttribute("lancer"));
  for (const auto& [key, value] : metadata) {
    if (const int* i = std::get_if<int>(&value)) header.insert(key, Imf::IntAttribute(*i));
    else if (const float* f = std::get_if<float>(&value)) header.insert(key, Imf::FloatAttribute(*f));
    else header.insert(key, Imf::StringAttribute(std::get<std::string>(value)));
  }
  return header;
}

}  // namespace

void use_all_cores() {
  static std::once_flag once;
  std::call_once(once, [] { Imf::setGlobalThreadCount(int(std::max(1u, std::thread::hardware_concurrency()))); });
}

void write_exr(const std::string& file, const Image& image, const OutputFormat& format, const ImageMetadata& metadata) {
  if (format.display) throw std::runtime_error("EXR holds linear values, not display-encoded ones");
  bool any_half = false;
  for (size_t c = 0; c < std::max(format.channels.size(), size_t(1)); ++c) {
    const PixelType t = channel_type(format, c);
    if (t != PixelType::Float && t != PixelType::Half) throw std::runtime_error("EXR pixels are float or half");
    any_half = any_half || t == PixelType::Half;
  }
  std::vector<int> index;
  for (const auto& name : format.channels) {
    const auto it = std::find(image.channels.begin(), image.channels.end(), name);
    if (it == image.channels.end()) throw std::runtime_error(fmt::format("the image has no channel \"{}\"", name));
    index.push_back(int(it - image.channels.begin()));
  }
  use_all_cores();
  const Imf::Header header = header_for(image, format, metadata);
  const Imath::Box2i data = header.dataWindow();
  const size_t nc = image.channels.size(), row = nc * size_t(image.width);
  std::vector<half> halves;
  if (any_half) halves.assign(image.pixels.begin(), image.pixels.end());
  Imf::FrameBuffer fb;
  for (size_t c = 0; c < index.size(); ++c) {
    const size_t k = size_t(index[c]);
    if (channel_type(format, c) == PixelType::Half) {
      fb.insert(format.channels[c], Imf::Slice::Make(Imf::HALF, halves.data() + k, data, sizeof(half) * nc, sizeof(half) * row));
    } else {
      fb.insert(format.channels[c], Imf::Slice::Make(Imf::FLOAT, image.pixels.data() + k, data, sizeof(float) * nc, sizeof(float) * row));
    }
  }
  Imf::OutputFile out(file.c_str(), header);
  out.setFrameBuffer(fb);
  out.writePixels(image.height);
}

}  // namespace lancer::exr
