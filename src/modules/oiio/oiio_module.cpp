// lancer's OpenImageIO module (liblancer_oiio.so): every image format other than lancer's own
// EXR path, loaded with dlopen on first use, because linking OpenImageIO costs each process
// 0.3-0.6 s of symbol binding across the ~250 libraries it pulls in (docs/startup.md).
#include "modules/oiio/module_api.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <exception>

namespace lancer::oiio {
namespace {

void fill_from_spec(const OIIO::ImageSpec& spec, Image& img) {
  img.width = spec.width;
  img.height = spec.height;
  img.x = spec.x;
  img.y = spec.y;
  img.full_width = spec.full_width;
  img.full_height = spec.full_height;
  img.channels = spec.channelnames;
  img.pixels.resize(size_t(img.width) * size_t(img.height) * size_t(spec.nchannels));
}

bool read_image(const std::string& path, Image& out, std::string& error) try {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    error = OIIO::geterror();
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  Image img;
  fill_from_spec(spec, img);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.pixels.data())) {
    error = "cannot read pixels: " + in->geterror();
    return false;
  }
  for (const auto& p : spec.extra_attribs) img.metadata[p.name().string()] = p.get_string();
  in->close();
  out = std::move(img);
  return true;
} catch (const std::exception& e) {
  error = e.what();
  return false;
}

bool decode_image(const unsigned char* bytes, size_t size, const std::string& name_hint, bool srgb_to_linear, Image& out,
                  std::string& error) try {
  OIIO::Filesystem::IOMemReader reader(bytes, size);
  // no config spec: a config without "oiio:ioproxy" would replace the proxy given here
  auto in = OIIO::ImageInput::open(name_hint, nullptr, &reader);
  if (!in) {
    error = OIIO::geterror();
    return false;
  }
  const OIIO::ImageSpec spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    error = "empty image";
    return false;
  }
  Image img;
  fill_from_spec(spec, img);
  img.x = img.y = 0;
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.pixels.data())) {
    error = in->geterror();
    return false;
  }
  if (srgb_to_linear && spec.nchannels >= 3) {
    // colour channels only; alpha stays linear
    OIIO::ImageBuf buf(OIIO::ImageSpec(spec.width, spec.height, spec.nchannels, OIIO::TypeDesc::FLOAT));
    buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, img.pixels.data());
    buf = OIIO::ImageBufAlgo::colorconvert(buf, "sRGB", "linear", false);
    buf.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, img.pixels.data());
  }
  out = std::move(img);
  return true;
} catch (const std::exception& e) {
  error = e.what();
  return false;
}

OIIO::TypeDesc type_of(PixelType t) {
  switch (t) {
    case PixelType::UInt8: return OIIO::TypeDesc::UINT8;
    case PixelType::UInt16: return OIIO::TypeDesc::UINT16;
    case PixelType::Half: return OIIO::TypeDesc::HALF;
    case PixelType::Float: break;
  }
  return OIIO::TypeDesc::FLOAT;
}

/// The written channels as a float buffer, display-encoded when the format asks for it.
bool encoded_buffer(const Image& image, const OutputFormat& format, OIIO::ImageBuf& buf, std::string& error) {
  OIIO::ImageSpec spec(image.width, image.height, image.channel_count(), OIIO::TypeDesc::FLOAT);
  spec.channelnames = image.channels;
  OIIO::ImageBuf all(spec);
  all.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.pixels.data());
  std::vector<int> order;
  for (const auto& name : format.channels) {
    const auto it = std::find(image.channels.begin(), image.channels.end(), name);
    if (it == image.channels.end()) {
      error = "the image has no channel \"" + name + "\"";
      return false;
    }
    order.push_back(int(it - image.channels.begin()));
  }
  buf = OIIO::ImageBufAlgo::channels(all, int(order.size()), order);
  const int alpha = format.alpha_channel;
  if (alpha >= 0) buf.specmod().alpha_channel = alpha;
  if (format.display) {
    // straight alpha: the colour divided by the coverage, then encoded; the alpha stays linear
    if (alpha >= 0) buf = OIIO::ImageBufAlgo::unpremult(buf);
    std::vector<float> gain(size_t(buf.nchannels()), std::exp2(format.exposure_ev));
    if (alpha >= 0) gain[size_t(alpha)] = 1.0f;
    OIIO::ImageBuf exposed = OIIO::ImageBufAlgo::mul(buf, gain);
    OIIO::ImageBuf encoded = format.srgb ? OIIO::ImageBufAlgo::colorconvert(exposed, "linear", "sRGB", false) : exposed;
    buf = OIIO::ImageBufAlgo::clamp(encoded, 0.0f, 1.0f);
  }
  if (buf.has_error()) {
    error = "colour conversion failed: " + buf.geterror();
    return false;
  }
  return true;
}

bool write_image(const std::string& file, const std::string& format_path, const Image& image, const OutputFormat& format,
                 const ImageMetadata& metadata, std::string& error) try {
  OIIO::ImageBuf buf;
  if (!encoded_buffer(image, format, buf, error)) return false;
  OIIO::ImageSpec spec(image.width, image.height, buf.nchannels(), type_of(format.pixel_type));
  spec.channelnames = buf.spec().channelnames;
  if (format.alpha_channel >= 0) {
    spec.alpha_channel = format.alpha_channel;
    if (format.display) spec.attribute("oiio:UnassociatedAlpha", 1);  // already straight: no second division
  }
  if (!format.display && (image.full_width > 0 || image.x != 0 || image.y != 0)) {
    // a crop: data window at (x, y), display window the full image
    spec.x = image.x;
    spec.y = image.y;
    spec.full_x = 0;
    spec.full_y = 0;
    spec.full_width = image.full_width > 0 ? image.full_width : image.width;
    spec.full_height = image.full_height > 0 ? image.full_height : image.height;
  }
  if (!format.compression.empty()) spec.attribute("compression", format.compression);
  spec.attribute("Software", "lancer");
  for (const auto& [key, value] : metadata) {
    if (const int* i = std::get_if<int>(&value)) spec.attribute(key, *i);
    else if (const float* f = std::get_if<float>(&value)) spec.attribute(key, *f);
    else spec.attribute(key, std::get<std::string>(value));
  }
  auto out = OIIO::ImageOutput::create(format_path);
  if (!out) {
    error = "no image writer: " + OIIO::geterror();
    return false;
  }
  std::vector<float> pixels(size_t(image.width) * size_t(image.height) * size_t(buf.nchannels()));
  buf.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, pixels.data());
  if (!out->open(file, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) || !out->close()) {
    error = out->geterror();
    return false;
  }
  return true;
} catch (const std::exception& e) {
  error = e.what();
  return false;
}

const ModuleApi api = {module_abi, LANCER_VERSION, read_image, decode_image, write_image};

}  // namespace
}  // namespace lancer::oiio

extern "C" __attribute__((visibility("default"))) const lancer::oiio::ModuleApi* lancer_oiio_module() {
  return &lancer::oiio::api;
}
