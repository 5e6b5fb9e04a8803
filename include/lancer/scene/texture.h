// Textures looked up by uv: a procedural checkerboard (image textures come with glTF).
#pragma once

#include "lancer/core/color.h"
#include "lancer/core/math.h"

#include <cmath>
#include <cstdint>

namespace lancer {

enum class TextureKind : uint8_t { Checker };

struct Texture {
  TextureKind kind = TextureKind::Checker;
  Rgb even{1.0f};
  Rgb odd{0.0f};
  float scale = 8.0f;  // checks per unit of uv
};

/// The texture's linear RGB value at uv.
inline Rgb eval_texture(const Texture& t, const Vec2& uv) {
  const int parity = int(std::floor(uv.x * t.scale)) + int(std::floor(uv.y * t.scale));
  return (parity & 1) ? t.odd : t.even;
}

}  // namespace lancer
