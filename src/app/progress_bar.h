// A one-line progress bar on stderr (percent, elapsed, ETA), drawn only when stderr is a TTY.
#pragma once

#include <chrono>

namespace lancer::app {

class ProgressBar {
 public:
  ProgressBar();
  void update(double fraction);
  void finish();
  bool enabled() const { return m_enabled; }

 private:
  bool m_enabled;
  bool m_drawn = false;
  std::chrono::steady_clock::time_point m_start;
};

}  // namespace lancer::app
