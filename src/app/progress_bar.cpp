// Progress bar drawing.
#include "app/progress_bar.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <string>

namespace lancer::app {

ProgressBar::ProgressBar() : m_enabled(::isatty(STDERR_FILENO) == 1), m_start(std::chrono::steady_clock::now()) {}

void ProgressBar::update(double fraction) {
  if (!m_enabled) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  const int width = 30;
  const int filled = int(fraction * width + 0.5);
  const std::string bar = std::string(size_t(filled), '=') + std::string(size_t(width - filled), ' ');
  const std::string eta = fraction > 0.0 ? fmt::format("{:.1f} s", elapsed * (1.0 - fraction) / fraction) : "?";
  std::fprintf(stderr, "\r[%s] %3d%%  elapsed %.1f s  ETA %s   ", bar.c_str(), int(fraction * 100.0), elapsed, eta.c_str());
  std::fflush(stderr);
  m_drawn = true;
}

void ProgressBar::finish() {
  if (m_enabled && m_drawn) std::fprintf(stderr, "\r%*s\r", 72, "");
}

}  // namespace lancer::app
