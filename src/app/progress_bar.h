// Progress on stderr: a one-line bar (percent, elapsed, ETA) when stderr is a TTY, or JSON lines
// for schedulers and dashboards.
#pragma once

#include <chrono>

namespace lancer::app {

class ProgressBar {
 public:
  enum class Mode { Bar, Json, None };
  explicit ProgressBar(Mode mode = Mode::Bar);
  void update(double fraction);
  void finish();
  bool enabled() const { return m_enabled; }

 private:
  Mode m_mode;
  bool m_enabled;
  bool m_drawn = false;
  std::chrono::steady_clock::time_point m_start;
  std::chrono::steady_clock::time_point m_last_json;
};

}  // namespace lancer::app
