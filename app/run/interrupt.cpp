// SIGINT / SIGTERM for long runs (see interrupt.h).
#include "app/run/interrupt.h"

#include <atomic>
#include <csignal>
#include <cstdint>
#include <ctime>

namespace app {
namespace {

std::atomic<int> received{0};
std::atomic<std::int64_t> first_at{0};  // CLOCK_MONOTONIC of the first signal, ns

// A second signal this soon after the first is the same stop delivered twice (`timeout -s INT`
// signals the child and its process group; a terminal's Ctrl-C reaches the whole group): it is
// not a user's second request to end at once.
constexpr std::int64_t kSameStopNs = 250'000'000;

std::int64_t monotonic_ns() {  // clock_gettime is async-signal-safe
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

extern "C" void on_signal(int signal) {
  const std::int64_t now = monotonic_ns();
  if (received.load() == 0) {
    first_at.store(now);
    received.store(signal);
    return;
  }
  if (now - first_at.load() < kSameStopNs) return;
  // A second stop: end the process at once, by the signal's default action.
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  sigemptyset(&fallback.sa_mask);
  sigaction(signal, &fallback, nullptr);
  raise(signal);
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int interrupt_signal() { return received.load(); }

int interrupted_exit_code(int signal) { return 128 + signal; }

void reset_interrupt() {
  received.store(0);
  first_at.store(0);
}

}  // namespace app
