// A study stopped by SIGINT or SIGTERM (app/run/interrupt.h): every unit's step loop steps through
// study_step, which throws StudyInterrupted once a signal has arrived; the command line reports it
// and exits 130 / 143. Units a study keeps on disk (`precision`'s DIR/units) are kept for
// --resume.
#pragma once

#include "sim/state.h"
#include "sim/step.h"

#include "app/run/interrupt.h"

#include <stdexcept>
#include <string>

namespace app {

class StudyInterrupted : public std::runtime_error {
 public:
  explicit StudyInterrupted(int signal)
      : std::runtime_error("stopped by signal " + std::to_string(signal)), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Whether a unit's error is a StudyInterrupted's: a stop cut the unit short, so it holds no result.
inline bool is_interruption(const std::string& error) {
  return error.rfind("stopped by signal ", 0) == 0;
}

// One step of a study's run; throws StudyInterrupted when a stop was asked for.
inline void study_step(sim::State& s) {
  sim::step(s);
  if (const int signal = interrupt_signal(); signal != 0) throw StudyInterrupted(signal);
}

}  // namespace app
