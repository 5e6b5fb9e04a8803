// Signal handling for renders.
#include "app/interrupt.h"

#include "lancer/io/image_writer.h"

#include <csignal>
#include <unistd.h>

namespace lancer::app {
namespace {

std::atomic<int> g_stop{0};
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int sig) {
  if (g_signal != 0) {
    // the second signal: leave now, without a half-written image
    const char* tmp = image_write_in_progress();
    if (tmp[0] != 0) ::unlink(tmp);
    ::_exit(128 + g_signal);
  }
  g_signal = sig;
  g_stop.store(1);
}

}  // namespace

std::atomic<int>& stop_flag() { return g_stop; }
int received_signal() { return int(g_signal); }

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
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
