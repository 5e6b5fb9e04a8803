// Piecewise-constant distributions over [0, 1) and [0, 1)^2 (marginal over rows, conditional
// per row), sampled by inverting their CDFs: what importance-samples an environment image.
#pragma once

#include "lancer/core/math.h"

#include <vector>

namespace lancer {

class Distribution1D {
 public:
  Distribution1D() = default;
  /// Non-negative weights of n equal cells over [0, 1).
  explicit Distribution1D(const std::vector<float>& weights);

  size_t size() const { return m_weights.size(); }
  double integral() const { return m_integral; }  // mean weight (sum / n)
  /// A point in [0, 1) with density weight(cell) / integral; `cell` receives its cell.
  float sample(float u, size_t& cell) const;
  /// The density at x in [0, 1).
  float pdf(float x) const;
  float cell_pdf(size_t cell) const { return m_integral > 0.0 ? float(m_weights[cell] / m_integral) : 0.0f; }

 private:
  std::vector<double> m_weights, m_cdf;  // cdf has n + 1 entries, cdf[n] = 1
  double m_integral = 0.0;
};

class Distribution2D {
 public:
  Distribution2D() = default;
  /// weights[row * width + column], rows along the second coordinate.
  Distribution2D(const std::vector<float>& weights, size_t width, size_t height);

  /// A point of [0, 1)^2 (x along a row, y across rows) and its density.
  Vec2 sample(const Vec2& u, float& pdf) const;
  float pdf(const Vec2& p) const;
  double integral() const { return m_marginal.integral(); }

 private:
  std::vector<Distribution1D> m_rows;
  Distribution1D m_marginal;
};

}  // namespace lancer
