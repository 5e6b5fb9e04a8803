// The film: linear RGB radiance per pixel, accumulated as weighted sums (and, on request, the
// per-pixel variance of the mean); knows no file formats.
#pragma once

#include "lancer/core/color.h"
#include "lancer/core/image.h"

#include <vector>

namespace lancer {

class Film {
 public:
  Film() = default;
  Film(int width, int height, bool track_variance = false);

  int width() const { return m_width; }
  int height() const { return m_height; }
  bool tracks_variance() const { return !m_sum_sq.empty(); }

  /// A sample of pixel (x, y) with box-filter weight 1 (also counted for the variance).
  void add(int x, int y, const Rgb& radiance) {
    add_weighted(x, y, radiance, 1.0f);
    add_to_variance(x, y, radiance);
  }

  /// A filtered contribution to pixel (x, y).
  void add_weighted(int x, int y, const Rgb& radiance, float weight) {
    const size_t i = size_t(y) * m_width + x;
    m_sum[i] += weight * radiance;
    m_weight[i] += weight;
  }

  /// A sample taken inside pixel (x, y), for the variance estimate (unfiltered).
  void add_to_variance(int x, int y, const Rgb& radiance) {
    if (m_sum_sq.empty()) return;
    const size_t i = size_t(y) * m_width + x;
    m_sum_sq[i] += glm::dvec3(radiance) * glm::dvec3(radiance);
    m_sum_plain[i] += glm::dvec3(radiance);
    ++m_count[i];
  }

  /// Reconstructed pixel value (weighted mean), black where nothing was added.
  Rgb pixel(int x, int y) const {
    const size_t i = size_t(y) * m_width + x;
    return m_weight[i] > 0.0f ? m_sum[i] / m_weight[i] : Rgb(0.0f);
  }

  /// Estimated variance of the pixel's mean (sample variance / n); needs track_variance.
  Rgb variance_of_mean(int x, int y) const;

  /// All pixels, row-major from the top-left, 3 floats each.
  std::vector<float> rgb() const;

  /// Channels R, G, B (and variance.R, variance.G, variance.B when tracked).
  Image to_image() const;

  /// to_image() plus the raw sums (state.* channels), from which from_state restores the film
  /// exactly: what a checkpoint or interrupted render stores so that --resume can go on.
  Image to_state_image() const;
  /// The film stored by to_state_image; false when the image has no state channels.
  static bool from_state(const Image& image, Film& film);

 private:
  int m_width = 0;
  int m_height = 0;
  std::vector<Rgb> m_sum;
  std::vector<float> m_weight;
  std::vector<glm::dvec3> m_sum_sq;  // only with track_variance
  std::vector<glm::dvec3> m_sum_plain;
  std::vector<uint32_t> m_count;

};

}  // namespace lancer
