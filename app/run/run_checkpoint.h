// A run's checkpoints: DIR/checkpoint/state_<step>.fbck, the state with what `fluidbed run
// --resume DIR` needs to go on with the run's outputs (headless runs write them as they go and at
// every stop; the UI's Quit writes one for the recording it ends).
#pragma once

#include "sim/case.h"
#include "sim/state.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace app {

// The checkpoint's records besides the state and the case.
struct RunCheckpoint {
  std::int64_t run_step = 0;    // DEM steps since the run began (the gas on)
  std::uint64_t csv_bytes = 0;  // diagnostics.csv's length at this state (rows after it go)
  double run_wall = 0;          // wall seconds of the run so far
  std::optional<std::size_t> frames, vtk;  // outputs written so far (a run that writes them)
  std::string settle = "{}";               // summary.json's "settle" object, as JSON text
  std::string run_id;                      // the run's identity (summary.json's run_id)
  std::string bubbles, bubbles_error;      // the bubble tracker as text, or why it stopped
};

std::filesystem::path checkpoint_dir(const std::filesystem::path& dir);

// The first line of a run's diagnostics.csv, with its newline (RunCheckpoint::csv_bytes counts
// from the start of it).
std::string run_csv_header();

// The folder's checkpoints, newest (largest step) first.
std::vector<std::filesystem::path> checkpoints(const std::filesystem::path& dir);

// A new run identity: 24 hex digits from std::random_device. A resumed run continues only the
// checkpoints of its own run (not one of another run dropped into its folder).
std::string new_run_id();

// Writes DIR/checkpoint/state_<state.step>.fbck and keeps the two newest. Throws
// sim::CheckpointError naming the file.
void write_run_checkpoint(const std::filesystem::path& dir, const sim::Case& setup,
                          const sim::State& state, const RunCheckpoint& records);

}  // namespace app
