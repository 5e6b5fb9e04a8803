// OpenImageIO input.
#include "lancer/io/image_reader.h"

#include "lancer/core/error.h"

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

namespace lancer {

Image read_image(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw UsageError(fmt::format("{}: cannot read image: {}", path, OIIO::geterror()));
  const OIIO::ImageSpec& spec = in->spec();
  Image img;
  img.width = spec.width;
  img.height = spec.height;
  img.x = spec.x;
  img.y = spec.y;
  img.full_width = spec.full_width;
  img.full_height = spec.full_height;
  img.channels = spec.channelnames;
  img.pixels.resize(size_t(img.width) * img.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.pixels.data())) {
    throw UsageError(fmt::format("{}: cannot read pixels: {}", path, in->geterror()));
  }
  for (const auto& p : spec.extra_attribs) img.metadata[p.name().string()] = p.get_string();
  in->close();
  return img;
}

}  // namespace lancer
