// The film: linear RGB radiance per pixel, accumulated as weighted sums (and, on request, the
// per-pixel variance of the mean and the AOVs, filtered with the same weights); knows no file
// formats.
#pragma once

#include "lancer/core/color.h"
#include "lancer/core/image.h"
#include "lancer/render/aov.h"

#include <vector>

namespace lancer {

class Film {
 public:
  Film() = default;
  /// aovs: the aov:: bits whose sums the film keeps (in double precision: a constant value
  /// averages back to itself exactly).
  Film(int width, int height, bool track_variance = false, uint8_t aovs = 0);

  int width() const { return m_width; }
  int height() const { return m_height; }
  bool tracks_variance() const { return !m_sum_sq.empty(); }
  uint8_t aovs() const { return m_aovs; }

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

  /// One sample's AOVs, with the weight its colour was given for pixel (x, y). Depth and
  /// position count hits only (they are averaged over the hits' weights), the rest every sample.
  void add_aov(int x, int y, const AovSample& s, float weight) {
    double* a = &m_aov[(size_t(y) * m_width + x) * m_aov_stride];
    const double w = weight;  // float x float products are exact in double
    a[0] += w;
    if (m_off_albedo) a[m_off_albedo] += w * s.albedo.r, a[m_off_albedo + 1] += w * s.albedo.g, a[m_off_albedo + 2] += w * s.albedo.b;
    if (m_off_normal) a[m_off_normal] += w * s.normal.x, a[m_off_normal + 1] += w * s.normal.y, a[m_off_normal + 2] += w * s.normal.z;
    if (!s.hit || !m_off_cover) return;
    a[m_off_cover] += w;
    if (m_off_depth) a[m_off_depth] += w * s.depth;
    if (m_off_position) {
      a[m_off_position] += w * s.position.x, a[m_off_position + 1] += w * s.position.y, a[m_off_position + 2] += w * s.position.z;
    }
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

  /// Channels R, G, B, then as kept: A, variance.R/G/B, albedo.R/G/B, normal.X/Y/Z, Z,
  /// position.X/Y/Z. Z is +inf and position 0 where no sample hit a surface.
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
  // AOV sums, m_aov_stride doubles per pixel: the weight, then each kept AOV at its offset (0 = not kept)
  uint8_t m_aovs = 0;
  int m_aov_stride = 0;
  int m_off_albedo = 0, m_off_normal = 0, m_off_cover = 0, m_off_depth = 0, m_off_position = 0;
  std::vector<double> m_aov;

  /// The AOV sums' names, one per double of a pixel (their state.* channels).
  std::vector<std::string> aov_sum_names() const;

};

}  // namespace lancer
