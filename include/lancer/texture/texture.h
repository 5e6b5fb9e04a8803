// Textures looked up by uv: a procedural checkerboard, or an image (bilinear, glTF wrap modes).
#pragma once

#include "lancer/core/math.h"

#include <cstdint>
#include <string>
#include <vector>

namespace lancer {

enum class TextureKind : uint8_t { Checker, Image };
enum class WrapMode : uint8_t { Repeat, MirroredRepeat, ClampToEdge };

struct Texture {
  TextureKind kind = TextureKind::Checker;
  std::string name;
  // checker
  Vec4 even{1.0f};
  Vec4 odd{0.0f, 0.0f, 0.0f, 1.0f};
  float scale = 8.0f;  // checks per unit of uv
  // image: RGBA texels, linear (sRGB images are decoded when loaded), row 0 = v 0 (top)
  int width = 0;
  int height = 0;
  std::vector<Vec4> texels;
  WrapMode wrap_u = WrapMode::Repeat;
  WrapMode wrap_v = WrapMode::Repeat;
  bool nearest = false;
};

/// The texture's value (linear RGBA) at uv; glTF convention: uv (0, 0) is the image's top-left.
Vec4 eval_texture(const Texture& t, const Vec2& uv);

}  // namespace lancer
