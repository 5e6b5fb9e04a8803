// glTF image decoding from memory through the OpenImageIO module (loaded by the first image a
// material uses), colour-converted there with ImageBufAlgo.
#include "io/gltf/gltf_images.h"

#include "io/image_module.h"
#include "lancer/core/error.h"

#include <fmt/format.h>

#include <cmath>

namespace lancer::gltf {
namespace {

/// A file name whose extension lets OpenImageIO pick the right reader.
std::string name_for(const tinygltf::Image& image) {
  const auto& b = image.image;
  if (b.size() >= 4 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G') return "image.png";
  if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return "image.jpg";
  if (image.mimeType == "image/png") return "image.png";
  if (image.mimeType == "image/jpeg") return "image.jpg";
  if (!image.uri.empty()) return image.uri;
  return "image.png";
}

}  // namespace

bool keep_encoded_image(tinygltf::Image* image, int, std::string*, std::string*, int, int, const unsigned char* bytes,
                        int size, void*) {
  image->image.assign(bytes, bytes + size);
  image->as_is = true;
  image->width = image->height = -1;
  return true;
}

Texture decode_image(const tinygltf::Image& image, bool srgb, const std::string& where) {
  if (image.image.empty()) {
    throw SceneError(fmt::format("{}: no image data{}", where, image.uri.empty() ? "" : " (cannot read \"" + image.uri + "\")"));
  }
  Image img;
  std::string error;
  if (!image_module(where).decode(image.image.data(), image.image.size(), name_for(image), srgb, img, error)) {
    throw SceneError(fmt::format("{}: cannot decode image: {}", where, error));
  }
  const int nc = img.channel_count();
  std::vector<float>& pixels = img.pixels;
  if (srgb && nc < 3) {
    // grey (+ alpha): the sRGB curve on the grey channel (the module decodes colour channels)
    for (size_t i = 0; i < pixels.size(); i += size_t(nc)) {
      float& v = pixels[i];
      v = v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
    }
  }
  Texture t;
  t.kind = TextureKind::Image;
  t.name = image.name.empty() ? image.uri : image.name;
  t.width = img.width;
  t.height = img.height;
  t.texels.resize(size_t(t.width) * t.height);
  for (size_t i = 0; i < t.texels.size(); ++i) {
    const float* p = &pixels[i * size_t(nc)];
    switch (nc) {
      case 1: t.texels[i] = Vec4(p[0], p[0], p[0], 1.0f); break;
      case 2: t.texels[i] = Vec4(p[0], p[0], p[0], p[1]); break;
      case 3: t.texels[i] = Vec4(p[0], p[1], p[2], 1.0f); break;
      default: t.texels[i] = Vec4(p[0], p[1], p[2], p[3]); break;
    }
  }
  return t;
}

}  // namespace lancer::gltf
