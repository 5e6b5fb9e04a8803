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

Image Film::to_state_image() const {
  Image img = to_image();
  const size_t n = size_t(m_width) * m_height, base = img.channels.size();
  std::vector<std::string> extra = {"state.sum.R", "state.sum.G", "state.sum.B", "state.weight"};
  if (tracks_variance()) {
    // double sums as hi + mid + lo floats (72 bits of mantissa) keep them exact
    for (const char* c : {"R", "G", "B"}) {
      for (const char* part : {"hi", "mid", "lo"}) extra.push_back(std::string("state.sumsq.") + c + "." + part);
      for (const char* part : {"hi", "mid", "lo"}) extra.push_back(std::string("state.sumplain.") + c + "." + part);
    }
    extra.push_back("state.count");
  }
  std::vector<float> pixels;
  pixels.reserve(n * (base + extra.size()));
  for (size_t i = 0; i < n; ++i) {
    for (size_t c = 0; c < base; ++c) pixels.push_back(img.pixels[i * base + c]);
    pixels.insert(pixels.end(), {m_sum[i].r, m_sum[i].g, m_sum[i].b, m_weight[i]});
    if (tracks_variance()) {
      for (int c = 0; c < 3; ++c) {
        for (double v : {m_sum_sq[i][c], m_sum_plain[i][c]}) {
          const float hi = float(v);
          const double rest = v - double(hi);
          const float mid = float(rest);
          pixels.insert(pixels.end(), {hi, mid, float(rest - double(mid))});
        }
      }
      pixels.push_back(float(m_count[i]));
    }
  }
  img.channels.insert(img.channels.end(), extra.begin(), extra.end());
  img.pixels = std::move(pixels);
  return img;
}

bool Film::from_state(const Image& img, Film& film) {
  auto index = [&](const std::string& name) {
    for (size_t c = 0; c < img.channels.size(); ++c)
      if (img.channels[c] == name) return int(c);
    return -1;
  };
  const int s = index("state.sum.R"), sg = index("state.sum.G"), sb = index("state.sum.B"), w = index("state.weight");
  if (s < 0 || sg < 0 || sb < 0 || w < 0) return false;
  const bool variance = index("state.count") >= 0;
  film = Film(img.width, img.height, variance);
  // the channels of each double sum (hi, mid, lo; files before mid existed have hi and lo)
  int parts[2][3][3];
  for (int c = 0; c < 3; ++c) {
    const std::string ch(1, "RGB"[c]);
    for (int k = 0; k < 2; ++k) {
      const std::string base = std::string(k == 0 ? "state.sumsq." : "state.sumplain.") + ch;
      parts[k][c][0] = index(base + ".hi"), parts[k][c][1] = index(base + ".mid"), parts[k][c][2] = index(base + ".lo");
      if (variance && (parts[k][c][0] < 0 || parts[k][c][2] < 0)) return false;
    }
  }
  const int count = index("state.count");
  const size_t nc = img.channels.size();
  for (size_t i = 0; i < size_t(img.width) * img.height; ++i) {
    const float* p = &img.pixels[i * nc];
    film.m_sum[i] = Rgb(p[s], p[sg], p[sb]);
    film.m_weight[i] = p[w];
    if (variance) {
      for (int c = 0; c < 3; ++c) {
        for (int k = 0; k < 2; ++k) {
          const int* q = parts[k][c];
          const double v = double(p[q[0]]) + (q[1] >= 0 ? double(p[q[1]]) : 0.0) + double(p[q[2]]);
          (k == 0 ? film.m_sum_sq : film.m_sum_plain)[i][c] = v;
        }
      }
      film.m_count[i] = uint32_t(p[count]);
    }
  }
  return true;
}

}  // namespace lancer
