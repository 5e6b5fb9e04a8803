// SIGINT/SIGTERM during a render: the first signal asks the renderer to stop after its pass (and
// to drop the pass after a grace time); copies of it that arrive within duplicate_window_seconds
// (the process and its process group both signalled by `timeout`, a shell, a job runner, Slurm)
// are the same stop; a signal later than that exits at once, removing any half-written file.
#pragma once

#include <atomic>
#include <chrono>
#include <thread>

namespace lancer::app {

/// Signals this soon after the first are taken as the same stop delivered again.
inline constexpr double duplicate_window_seconds = 1.0;

/// 0 = go on, 1 = stop after the current pass, 2 = stop now (read by the renderer).
std::atomic<int>& stop_flag();

/// The signal that asked to stop (SIGINT, SIGTERM), 0 when none.
int received_signal();

/// Copies of the stop that arrived within the window and were ignored.
int duplicate_signals();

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
