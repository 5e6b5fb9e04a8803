// Film readout, and its exact state for checkpoints and --resume.
#include "lancer/render/film.h"

#include <algorithm>
#include <limits>

namespace lancer {
namespace {

/// A double as hi + mid + lo floats (72 bits of mantissa): stored in float channels, exactly.
void push_split(std::vector<float>& out, double v) {
  const float hi = float(v);
  const double rest = v - double(hi);
  const float mid = float(rest);
  out.insert(out.end(), {hi, mid, float(rest - double(mid))});
}

}  // namespace

Film::Film(int width, int height, bool track_variance, uint8_t aovs)
    : m_width(width), m_height(height), m_sum(size_t(width) * height, Rgb(0.0f)), m_weight(size_t(width) * height, 0.0f) {
  if (track_variance) {
    m_sum_sq.assign(size_t(width) * height, glm::dvec3(0.0));
    m_sum_plain.assign(size_t(width) * height, glm::dvec3(0.0));
    m_count.assign(size_t(width) * height, 0);
  }
  m_aovs = aovs & aov::all;
  if (m_aovs) {
    int n = 1;  // the weight
    if (m_aovs & aov::albedo) m_off_albedo = n, n += 3;
    if (m_aovs & aov::normal) m_off_normal = n, n += 3;
    if (m_aovs & (aov::depth | aov::position | aov::alpha)) m_off_cover = n, n += 1;
    if (m_aovs & aov::depth) m_off_depth = n, n += 1;
    if (m_aovs & aov::position) m_off_position = n, n += 3;
    m_aov_stride = n;
    m_aov.assign(size_t(width) * height * size_t(n), 0.0);
  }
}

std::vector<std::string> Film::aov_sum_names() const {
  std::vector<std::string> names;
  if (!m_aovs) return names;
  names.push_back("aov.weight");
  if (m_off_albedo) names.insert(names.end(), {"albedo.R", "albedo.G", "albedo.B"});
  if (m_off_normal) names.insert(names.end(), {"normal.X", "normal.Y", "normal.Z"});
  if (m_off_cover) names.push_back("aov.coverage");
  if (m_off_depth) names.push_back("Z");
  if (m_off_position) names.insert(names.end(), {"position.X", "position.Y", "position.Z"});
  return names;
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
  if (m_aovs & aov::alpha) img.channels.push_back("A");
  if (tracks_variance()) img.channels.insert(img.channels.end(), {"variance.R", "variance.G", "variance.B"});
  if (m_aovs & aov::albedo) img.channels.insert(img.channels.end(), {"albedo.R", "albedo.G", "albedo.B"});
  if (m_aovs & aov::normal) img.channels.insert(img.channels.end(), {"normal.X", "normal.Y", "normal.Z"});
  if (m_aovs & aov::depth) img.channels.push_back("Z");
  if (m_aovs & aov::position) img.channels.insert(img.channels.end(), {"position.X", "position.Y", "position.Z"});
  img.pixels.reserve(size_t(m_width) * m_height * img.channels.size());
  for (int y = 0; y < m_height; ++y) {
    for (int x = 0; x < m_width; ++x) {
      const Rgb c = pixel(x, y);
      img.pixels.insert(img.pixels.end(), {c.r, c.g, c.b});
      const double* a = m_aovs ? &m_aov[(size_t(y) * m_width + x) * m_aov_stride] : nullptr;
      // the weighted mean over every sample, or over the samples that hit a surface
      auto mean = [&](int off, float none) { return a[0] > 0.0 ? float(a[off] / a[0]) : none; };
      auto hit_mean = [&](int off, float none) { return a[m_off_cover] > 0.0 ? float(a[off] / a[m_off_cover]) : none; };
      if (m_aovs & aov::alpha) img.pixels.push_back(std::clamp(mean(m_off_cover, 0.0f), 0.0f, 1.0f));
      if (tracks_variance()) {
        const Rgb v = variance_of_mean(x, y);
        img.pixels.insert(img.pixels.end(), {v.r, v.g, v.b});
      }
      if (m_off_albedo)
        for (int k = 0; k < 3; ++k) img.pixels.push_back(mean(m_off_albedo + k, 0.0f));
      if (m_off_normal)
        for (int k = 0; k < 3; ++k) img.pixels.push_back(mean(m_off_normal + k, 0.0f));
      if (m_off_depth) img.pixels.push_back(hit_mean(m_off_depth, std::numeric_limits<float>::infinity()));
      if (m_off_position)
        for (int k = 0; k < 3; ++k) img.pixels.push_back(hit_mean(m_off_position + k, 0.0f));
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
  const std::vector<std::string> aov_names = aov_sum_names();
  for (const std::string& name : aov_names)
    for (const char* part : {"hi", "mid", "lo"}) extra.push_back("state." + name + "." + part);
  std::vector<float> pixels;
  pixels.reserve(n * (base + extra.size()));
  for (size_t i = 0; i < n; ++i) {
    for (size_t c = 0; c < base; ++c) pixels.push_back(img.pixels[i * base + c]);
    pixels.insert(pixels.end(), {m_sum[i].r, m_sum[i].g, m_sum[i].b, m_weight[i]});
    if (tracks_variance()) {
      for (int c = 0; c < 3; ++c) {
        for (double v : {m_sum_sq[i][c], m_sum_plain[i][c]}) push_split(pixels, v);
      }
      pixels.push_back(float(m_count[i]));
    }
    for (int k = 0; k < m_aov_stride; ++k) push_split(pixels, m_aov[i * size_t(m_aov_stride) + k]);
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
  uint8_t aovs = 0;
  if (index("state.albedo.R.hi") >= 0) aovs |= aov::albedo;
  if (index("state.normal.X.hi") >= 0) aovs |= aov::normal;
  if (index("state.Z.hi") >= 0) aovs |= aov::depth;
  if (index("state.position.X.hi") >= 0) aovs |= aov::position;
  if (index("state.aov.coverage.hi") >= 0 && index("A") >= 0) aovs |= aov::alpha;
  film = Film(img.width, img.height, variance, aovs);
  const std::vector<std::string> aov_names = film.aov_sum_names();
  std::vector<int> aov_parts;
  for (const std::string& name : aov_names) {
    for (const char* part : {".hi", ".mid", ".lo"}) {
      aov_parts.push_back(index("state." + name + part));
      if (aov_parts.back() < 0) return false;
    }
  }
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
    for (int k = 0; k < film.m_aov_stride; ++k) {
      const int* q = &aov_parts[size_t(k) * 3];
      film.m_aov[i * size_t(film.m_aov_stride) + k] = double(p[q[0]]) + double(p[q[1]]) + double(p[q[2]]);
    }
  }
  return true;
}

}  // namespace lancer
