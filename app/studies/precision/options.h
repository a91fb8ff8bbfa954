// The options of `fluidbed precision` (app/studies/precision/study.h), which the study's results
// keep beside what it measured.
#pragma once

#include <string>
#include <vector>

namespace app {

struct PrecisionOptions {
  bool quick = false;              // short ladders, short phases, 2 pourings (CI)
  std::vector<std::string> knobs;  // empty: every knob (app/precision/ladders.h)
  int jobs = 0;                    // units run at once; 0 = one per core
  int seeds = 0;                   // pourings; 0 = 3 (quick: 2)
  bool progress = true;            // a line per finished unit on stderr
  std::string command;             // the command line, for the report
  // Rewrite the report, figures and presets.toml from DIR/results.json of an earlier run of the
  // same case, knobs and --quick, running nothing (its command and wall time are kept).
  bool report_only = false;
  // Reuse the units an earlier run of the same case and options finished (DIR/units/*.json,
  // written as each unit finishes); run only the rest.
  bool resume = false;
  // Print the plan (each distinct setting, the rungs it serves, its simulated time and particle
  // steps) and its estimated wall time at `rate` particle steps per second per unit, run nothing.
  bool plan = false;
  double rate = 0;  // 0: kPlanRate
};

}  // namespace app
