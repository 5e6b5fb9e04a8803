// SIGINT/SIGTERM during a render: the first signal asks the renderer to stop after its pass (and
// to drop the pass after a grace time), the second exits at once, removing any half-written file.
#pragma once

#include <atomic>
#include <chrono>
#include <thread>

namespace lancer::app {

/// 0 = go on, 1 = stop after the current pass, 2 = stop now (read by the renderer).
std::atomic<int>& stop_flag();

/// The signal that asked to stop (SIGINT, SIGTERM), 0 when none.
int received_signal();

void install_interrupt_handlers();

/// While alive: once a stop is asked, waits `grace` and then makes the stop immediate.
class GraceWatchdog {
 public:
  explicit GraceWatchdog(std::chrono::milliseconds grace);
  ~GraceWatchdog();

 private:
  std::atomic<bool> m_done{false};
  std::thread m_thread;
};

}  // namespace lancer::app
