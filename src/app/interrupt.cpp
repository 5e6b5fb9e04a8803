// Signal handling for renders: one stop however many times it is delivered, a later one exits.
#include "app/interrupt.h"

#include "lancer/io/image_writer.h"

#include <csignal>
#include <ctime>
#include <unistd.h>

namespace lancer::app {
namespace {

std::atomic<int> g_stop{0};
volatile std::sig_atomic_t g_signal = 0;
volatile std::sig_atomic_t g_duplicates = 0;
timespec g_first{};  // when the first signal arrived (CLOCK_MONOTONIC)

double seconds_since(const timespec& t) {
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe
  return double(now.tv_sec - t.tv_sec) + 1e-9 * double(now.tv_nsec - t.tv_nsec);
}

extern "C" void on_signal(int sig) {
  if (g_signal != 0) {
    // `timeout`, shells, job runners and Slurm deliver one stop to the process and to its group:
    // copies within the window are the same stop
    if (seconds_since(g_first) < duplicate_window_seconds) {
      g_duplicates = g_duplicates + 1;
      return;
    }
    // a second stop: leave now, without a half-written image
    const char* tmp = image_write_in_progress();
    if (tmp[0] != 0) ::unlink(tmp);
    ::_exit(128 + g_signal);
  }
  ::clock_gettime(CLOCK_MONOTONIC, &g_first);
  g_signal = sig;
  g_stop.store(1);
}

}  // namespace

std::atomic<int>& stop_flag() { return g_stop; }
int received_signal() { return int(g_signal); }
int duplicate_signals() { return int(g_duplicates); }

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGINT);  // one handler at a time
  sigaddset(&sa.sa_mask, SIGTERM);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

GraceWatchdog::GraceWatchdog(std::chrono::milliseconds grace)
    : m_thread([this, grace] {
        while (!m_done && g_stop.load() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (m_done) return;
        const auto deadline = std::chrono::steady_clock::now() + grace;
        while (!m_done && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (!m_done) g_stop.store(2);
      }) {}

GraceWatchdog::~GraceWatchdog() {
  m_done = true;
  m_thread.join();
}

}  // namespace lancer::app
