// Pixel reconstruction filters: box, tent, Gaussian and Mitchell-Netravali, separable in x and y.
#pragma once

#include "lancer/scene/render_settings.h"

namespace lancer {

struct PixelFilter {
  FilterKind kind = FilterKind::Box;
  float radius = 0.5f;  // in pixels; a sample at offset (dx, dy) counts where -r < dx <= r, -r < dy <= r

  /// Weight of a sample at offset (dx, dy) pixels from a pixel centre.
  float eval(float dx, float dy) const { return eval_1d(dx) * eval_1d(dy); }
  float eval_1d(float d) const;
};

/// The customary radius: box 0.5, tent 1, Gaussian 1.5 (sigma 0.5), Mitchell 2.
float default_filter_radius(FilterKind kind);

}  // namespace lancer
