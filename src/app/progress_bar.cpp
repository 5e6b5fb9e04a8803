// Progress bar drawing.
#include "app/progress_bar.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace lancer::app {

ProgressBar::ProgressBar(Mode mode)
    : m_mode(mode),
      m_enabled(mode == Mode::Json || (mode == Mode::Bar && ::isatty(STDERR_FILENO) == 1)),
      m_start(std::chrono::steady_clock::now()),
      m_last_json(m_start) {}

void ProgressBar::update(double fraction) {
  if (!m_enabled) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - m_start).count();
  if (m_mode == Mode::Json) {
    // at most every half second, and the end
    if (fraction < 1.0 && now - m_last_json < std::chrono::milliseconds(500)) return;
    m_last_json = now;
    std::fprintf(stderr, "{\"progress\": %.6f, \"elapsed_s\": %.3f}\n", fraction, elapsed);
    std::fflush(stderr);
    return;
  }
  const int width = 30;
  const int filled = int(std::lround(fraction * width));
  const std::string bar = std::string(size_t(filled), '=') + std::string(size_t(width - filled), ' ');
  const std::string eta = fraction > 0.0 ? fmt::format("{:.1f} s", elapsed * (1.0 - fraction) / fraction) : "?";
  std::fprintf(stderr, "\r[%s] %3d%%  elapsed %.1f s  ETA %s   ", bar.c_str(), int(fraction * 100.0), elapsed, eta.c_str());
  std::fflush(stderr);
  m_drawn = true;
}

void ProgressBar::finish() {
  if (m_mode == Mode::Bar && m_enabled && m_drawn) std::fprintf(stderr, "\r%*s\r", 72, "");
}

}  // namespace lancer::app
