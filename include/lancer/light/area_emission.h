// What an area light emits: the radiance of its material (times its emission texture at the
// point's uv), from its front side or from both.
#pragma once

#include "lancer/core/color.h"
#include "lancer/texture/texture.h"

#include <cstdint>
#include <vector>

namespace lancer {

struct AreaEmission {
  Rgb radiance{0.0f};
  int32_t texture = -1;     // emission texture (index into the scene's textures), -1 = none
  bool two_sided = false;
  uint32_t object = 0;      // the scene object that shows the light
};

/// The emitted radiance at a point with texture coordinates uv (the same value whether the point
/// was found by a ray or chosen by light sampling).
inline Rgb emitted_radiance(const Rgb& radiance, int32_t texture, const std::vector<Texture>& textures, const Vec2& uv) {
  return texture >= 0 ? radiance * Rgb(eval_texture(textures[size_t(texture)], uv)) : radiance;
}
inline Rgb emitted_radiance(const AreaEmission& e, const std::vector<Texture>& textures, const Vec2& uv) {
  return emitted_radiance(e.radiance, e.texture, textures, uv);
}

/// Power used to choose among lights: luminance x area x pi (x 2 when two-sided).
inline float emission_power(const AreaEmission& e, float area) {
  return luminance(e.radiance) * area * pi * (e.two_sided ? 2.0f : 1.0f);
}

}  // namespace lancer
