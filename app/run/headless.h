// Headless runs: pour, settle and advance a case, writing summary.json and diagnostics.csv.
#pragma once

#include "sim/case.h"

#include <filesystem>
#include <memory>

namespace sim {
struct ParticleTable;
}

namespace app {

struct RunOptions {
  std::filesystem::path out_dir = "out";
  bool progress = true;  // progress line on stderr
  bool force = false;    // a folder holding a previous run: move that run aside
  bool resume = false;   // continue the run in out_dir from its last checkpoint (case ignored)
  // A bed read from a file (--from FILE.vtu/.vtp) in place of the pour; its path for the summary.
  std::shared_ptr<const sim::ParticleTable> initial;
  std::filesystem::path initial_file;
};

// Returns the process exit code: 0 done, 1 the folder holds a previous run (neither force nor
// resume), 2 a bad initial-state file, 3 blew up, 4 a write failed or the folder is in use,
// 128 + signal when SIGINT/SIGTERM stopped it. Everything written so far is kept; the last state
// is checkpointed unless the run blew up.
int run_headless(const sim::Case& setup, const RunOptions& options);

}  // namespace app
