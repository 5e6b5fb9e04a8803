// Pixel reconstruction filters: box, tent, Gaussian and Mitchell-Netravali, separable in x and y.
#pragma once

#include <cstdint>
#include <string>

namespace lancer {

enum class FilterKind : uint8_t { Box, Tent, Gaussian, Mitchell };

struct PixelFilter {
  FilterKind kind = FilterKind::Box;
  float radius = 0.5f;  // in pixels; a sample at offset (dx, dy) counts where -r < dx <= r, -r < dy <= r

  /// Weight of a sample at offset (dx, dy) pixels from a pixel centre.
  float eval(float dx, float dy) const { return eval_1d(dx) * eval_1d(dy); }
  float eval_1d(float d) const;
};

/// Parses "box" / "tent" / "gaussian" / "mitchell"; false otherwise.
bool parse_filter_kind(const std::string& name, FilterKind& kind);
const char* filter_name(FilterKind kind);
/// The customary radius: box 0.5, tent 1, Gaussian 1.5 (sigma 0.5), Mitchell 2.
float default_filter_radius(FilterKind kind);

}  // namespace lancer
