// Headless runs: pour, settle and advance a case, writing summary.json and diagnostics.csv.
#pragma once

#include "sim/case.h"

#include <filesystem>

namespace app {

struct RunOptions {
  std::filesystem::path out_dir = "out";
  bool progress = true;  // progress line on stderr
};

// Returns the process exit code: 0 done, 3 blew up (everything written so far is kept).
int run_headless(const sim::Case& setup, const RunOptions& options);

}  // namespace app
