// False-colour and signed difference images.
#include "lancer/compare/diff_image.h"

#include "lancer/io/image_writer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

namespace lancer {
namespace {

std::array<float, 3> ramp(double e) {
  // control points at 0, 0.25, 0.5, 0.75, 1, 2 (x scale)
  static const float stops[6][3] = {{0, 0, 0}, {0, 0.2f, 0.9f}, {0, 0.8f, 0.3f}, {0.95f, 0.9f, 0}, {0.95f, 0.1f, 0}, {1, 1, 1}};
  static const double at[6] = {0.0, 0.25, 0.5, 0.75, 1.0, 2.0};
  e = std::clamp(e, 0.0, 2.0);
  int i = 0;
  while (i < 4 && e > at[i + 1]) ++i;
  const float t = float((e - at[i]) / (at[i + 1] - at[i]));
  return {stops[i][0] + t * (stops[i + 1][0] - stops[i][0]), stops[i][1] + t * (stops[i + 1][1] - stops[i][1]),
          stops[i][2] + t * (stops[i + 1][2] - stops[i][2])};
}

}  // namespace

Image false_colour_error(const Image& test, const Image& reference, double scale) {
  Image out;
  out.width = test.width;
  out.height = test.height;
  out.channels = {"R", "G", "B"};
  out.pixels.resize(size_t(out.width) * out.height * 3);
  const int nc = test.channel_count();
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      double e = 0.0;
      bool nonfinite = false;
      for (int c = 0; c < nc; ++c) {
        const double d = double(test.at(x, y, c)) - reference.at(x, y, c);
        if (!std::isfinite(d)) nonfinite = true;
        else e = std::max(e, std::abs(d));
      }
      const std::array<float, 3> col = nonfinite ? std::array<float, 3>{1, 0, 1} : ramp(scale > 0 ? e / scale : 0.0);
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = col[size_t(c)];
    }
  }
  return out;
}

Image signed_difference(const Image& test, const Image& reference) {
  Image out = test;
  out.metadata.clear();
  for (size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] = test.pixels[i] - reference.pixels[i];
  return out;
}

std::vector<std::string> write_diff_images(const std::string& out, const Image& test, const Image& reference, double scale) {
  namespace fs = std::filesystem;
  const fs::path p(out);
  const bool out_is_exr = image_kind_for(out) == ImageKind::Exr;
  const std::string raw = (p.parent_path() / (p.stem().string() + (out_is_exr ? "-raw.exr" : ".exr"))).string();
  write_image(out, false_colour_error(test, reference, scale), {}, 0.0f, false);
  write_image(raw, signed_difference(test, reference), {}, 0.0f);
  return {out, raw};
}

}  // namespace lancer
