// Film readout.
#include "lancer/render/film.h"

namespace lancer {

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

}  // namespace lancer
