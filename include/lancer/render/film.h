// The film: linear RGB radiance per pixel, accumulated as weighted sums; knows no file formats.
#pragma once

#include "lancer/core/color.h"

#include <vector>

namespace lancer {

class Film {
 public:
  Film() = default;
  Film(int width, int height) : m_width(width), m_height(height), m_sum(size_t(width) * height, Rgb(0.0f)), m_weight(size_t(width) * height, 0.0f) {}

  int width() const { return m_width; }
  int height() const { return m_height; }

  void add(int x, int y, const Rgb& radiance, float weight = 1.0f) {
    const size_t i = size_t(y) * m_width + x;
    m_sum[i] += weight * radiance;
    m_weight[i] += weight;
  }

  /// Reconstructed pixel value (weighted mean), black where nothing was added.
  Rgb pixel(int x, int y) const {
    const size_t i = size_t(y) * m_width + x;
    return m_weight[i] > 0.0f ? m_sum[i] / m_weight[i] : Rgb(0.0f);
  }

  /// All pixels, row-major from the top-left, 3 floats each.
  std::vector<float> rgb() const;

 private:
  int m_width = 0;
  int m_height = 0;
  std::vector<Rgb> m_sum;
  std::vector<float> m_weight;
};

}  // namespace lancer
