// Piecewise-constant 1D and 2D distributions.
#include "lancer/light/piecewise_distribution.h"

#include <algorithm>

namespace lancer {

Distribution1D::Distribution1D(const std::vector<float>& weights) : m_weights(weights.begin(), weights.end()) {
  const size_t n = m_weights.size();
  m_cdf.assign(n + 1, 0.0);
  for (size_t i = 0; i < n; ++i) m_cdf[i + 1] = m_cdf[i] + std::max(0.0, m_weights[i]);
  m_integral = n ? m_cdf[n] / double(n) : 0.0;
  if (m_cdf[n] > 0.0) {
    for (double& c : m_cdf) c /= m_cdf[n];
  } else {
    for (size_t i = 0; i <= n; ++i) m_cdf[i] = double(i) / double(std::max<size_t>(n, 1));
  }
}

float Distribution1D::sample(float u, size_t& cell) const {
  const size_t n = m_weights.size();
  // the last cell whose cdf start is <= u, skipping empty cells
  const auto it = std::upper_bound(m_cdf.begin(), m_cdf.end(), double(u));
  cell = std::min(size_t(std::max<ptrdiff_t>(it - m_cdf.begin() - 1, 0)), n - 1);
  while (cell + 1 < n && !(m_cdf[cell + 1] > m_cdf[cell])) ++cell;
  const double width = m_cdf[cell + 1] - m_cdf[cell];
  const double t = width > 0.0 ? (double(u) - m_cdf[cell]) / width : 0.5;
  return std::min(float((double(cell) + std::clamp(t, 0.0, 1.0)) / double(n)), 0x1.fffffep-1f);
}

float Distribution1D::pdf(float x) const {
  const size_t n = m_weights.size();
  if (n == 0) return 0.0f;
  return cell_pdf(std::min(size_t(std::max(0.0f, x) * float(n)), n - 1));
}

Distribution2D::Distribution2D(const std::vector<float>& weights, size_t width, size_t height) {
  std::vector<float> row_integrals(height);
  m_rows.reserve(height);
  for (size_t y = 0; y < height; ++y) {
    m_rows.emplace_back(std::vector<float>(weights.begin() + ptrdiff_t(y * width), weights.begin() + ptrdiff_t((y + 1) * width)));
    row_integrals[y] = float(m_rows.back().integral());
  }
  m_marginal = Distribution1D(row_integrals);
}

Vec2 Distribution2D::sample(const Vec2& u, float& pdf) const {
  size_t row = 0, column = 0;
  const float y = m_marginal.sample(u.y, row);
  const float x = m_rows[row].sample(u.x, column);
  pdf = m_marginal.cell_pdf(row) * m_rows[row].cell_pdf(column);
  return Vec2(x, y);
}

float Distribution2D::pdf(const Vec2& p) const {
  const size_t h = m_rows.size();
  if (h == 0) return 0.0f;
  const size_t row = std::min(size_t(std::max(0.0f, p.y) * float(h)), h - 1);
  return m_marginal.cell_pdf(row) * m_rows[row].pdf(p.x);
}

}  // namespace lancer
