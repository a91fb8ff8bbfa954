// SIGINT / SIGTERM for long runs: the first signal asks the run to stop after its step (it then
// writes a checkpoint and summary.json with status "interrupted" and exits 130 / 143); a second one
// ends the process at once (the default action), unless it comes within 250 ms of the first: then
// it is the same stop delivered twice (to the process and to its group, as `timeout` does).
#pragma once

namespace app {

// Installs the handlers (idempotent); the run polls interrupt_signal().
void install_interrupt_handlers();
// 0 while no signal arrived, else SIGINT or SIGTERM.
int interrupt_signal();
// The exit code of a run stopped by `signal`: 128 + signal (130 for SIGINT, 143 for SIGTERM).
int interrupted_exit_code(int signal);
// Tests: forget a signal that arrived.
void reset_interrupt();

}  // namespace app
