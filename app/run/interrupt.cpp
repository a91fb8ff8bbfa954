// SIGINT / SIGTERM for long runs (see interrupt.h).
#include "app/run/interrupt.h"

#include <atomic>
#include <csignal>

namespace app {
namespace {

std::atomic<int> received{0};

extern "C" void on_signal(int signal) {
  received.store(signal);
  std::signal(signal, SIG_DFL);  // a second one ends the process at once
}

}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

int interrupt_signal() { return received.load(); }

int interrupted_exit_code(int signal) { return 128 + signal; }

void reset_interrupt() { received.store(0); }

}  // namespace app
