// Environment images and the built-in studio environment.
#include "lancer/io/environment_loader.h"

#include "lancer/core/error.h"
#include "lancer/io/image_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace lancer {

Environment load_environment_image(const std::string& path) {
  const Image img = read_image(path);
  if (img.width < 2 || img.height < 3) {
    throw UsageError(fmt::format("{}: an environment image needs at least 2 x 3 pixels, this one has {} x {}", path, img.width, img.height));
  }
  // R, G, B by name, or a single grey channel
  auto find = [&](const char* name) {
    const auto it = std::find(img.channels.begin(), img.channels.end(), name);
    return it == img.channels.end() ? -1 : int(it - img.channels.begin());
  };
  int r = find("R"), g = find("G"), b = find("B");
  if (r < 0 || g < 0 || b < 0) r = g = b = 0;
  Environment env;
  env.enabled = true;
  env.width = img.width;
  env.height = img.height;
  env.source = path;
  env.texels.resize(size_t(img.width) * size_t(img.height));
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const Rgb t(img.at(x, y, r), img.at(x, y, g), img.at(x, y, b));
      if (!is_finite(t) || t.r < 0.0f || t.g < 0.0f || t.b < 0.0f) {
        throw UsageError(fmt::format("{}: pixel ({}, {}) holds ({}, {}, {}): environment radiance must be finite and >= 0", path, x, y,
                                     t.r, t.g, t.b));
      }
      env.texels[size_t(y) * size_t(img.width) + size_t(x)] = t;
    }
  }
  return env;
}

Environment constant_environment(const Rgb& radiance) {
  Environment env;
  env.enabled = true;
  env.radiance = radiance;
  env.source = fmt::format("constant ({}, {}, {})", radiance.r, radiance.g, radiance.b);
  return env;
}

Environment studio_environment() {
  const int w = 256, h = 128;
  Environment env;
  env.enabled = true;
  env.width = w;
  env.height = h;
  env.source = "built-in studio";
  env.texels.resize(size_t(w) * size_t(h));
  // a unit direction for each texel (Mitsuba's envmap convention, like the lookup)
  const Vec3 key = glm::normalize(Vec3(-0.6f, 0.65f, 0.45f)), rim = glm::normalize(Vec3(0.7f, 0.35f, -0.6f));
  for (int y = 0; y < h; ++y) {
    const float theta = pi * float(y) / float(h - 1);
    for (int x = 0; x < w; ++x) {
      const float phi = 2.0f * pi * (float(x) + 0.5f) / float(w);
      const Vec3 d(std::sin(phi) * std::sin(theta), std::cos(theta), -std::cos(phi) * std::sin(theta));
      const float up = std::max(0.0f, d.y), down = std::max(0.0f, -d.y);
      // sky: a soft overhead softbox and a gentle gradient to the horizon; ground: a darker grey
      float l = 0.35f + 0.45f * up * up;
      l += 1.6f * std::pow(std::max(0.0f, glm::dot(d, key)), 24.0f);   // soft key box
      l += 0.6f * std::pow(std::max(0.0f, glm::dot(d, rim)), 16.0f);   // dimmer rim box
      l = glm::mix(l, 0.18f + 0.05f * (1.0f - down), std::clamp(down * 6.0f, 0.0f, 1.0f));
      env.texels[size_t(y) * size_t(w) + size_t(x)] = Rgb(l);
    }
  }
  return env;
}

}  // namespace lancer
