// Film readout.
#include "lancer/render/film.h"

namespace lancer {

Film::Film(int width, int height, bool track_variance)
    : m_width(width), m_height(height), m_sum(size_t(width) * height, Rgb(0.0f)), m_weight(size_t(width) * height, 0.0f) {
  if (track_variance) {
    m_sum_sq.assign(size_t(width) * height, glm::dvec3(0.0));
    m_sum_plain.assign(size_t(width) * height, glm::dvec3(0.0));
    m_count.assign(size_t(width) * height, 0);
  }
}

Rgb Film::variance_of_mean(int x, int y) const {
  const size_t i = size_t(y) * m_width + x;
  const double n = m_count[i];
  if (n < 2.0) return Rgb(0.0f);
  const glm::dvec3 mean = m_sum_plain[i] / n;
  const glm::dvec3 var = glm::max(glm::dvec3(0.0), (m_sum_sq[i] - n * mean * mean) / (n - 1.0));
  return Rgb(var / n);
}

std::vector<float> Film::rgb() const {
  std::vector<float> out;
  out.reserve(size_t(m_width) * m_height * 3);
  for (int y = 0; y < m_height; ++y) {
    for (int x = 0; x < m_width; ++x) {
      const Rgb c = pixel(x, y);
      out.insert(out.end(), {c.r, c.g, c.b});
    }
  }
  return out;
}

Image Film::to_image() const {
  Image img;
  img.width = m_width;
  img.height = m_height;
  img.channels = {"R", "G", "B"};
  if (tracks_variance()) img.channels.insert(img.channels.end(), {"variance.R", "variance.G", "variance.B"});
  img.pixels.reserve(size_t(m_width) * m_height * img.channels.size());
  for (int y = 0; y < m_height; ++y) {
    for (int x = 0; x < m_width; ++x) {
      const Rgb c = pixel(x, y);
      img.pixels.insert(img.pixels.end(), {c.r, c.g, c.b});
      if (tracks_variance()) {
        const Rgb v = variance_of_mean(x, y);
        img.pixels.insert(img.pixels.end(), {v.r, v.g, v.b});
      }
    }
  }
  return img;
}

}  // namespace lancer
