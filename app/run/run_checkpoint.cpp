// A run's checkpoints; see run_checkpoint.h.
#include "app/run/run_checkpoint.h"

#include "sim/checkpoint.h"
#include "sim/diagnostics.h"

#include <algorithm>
#include <cstdio>
#include <random>
#include <system_error>

namespace app {

namespace fs = std::filesystem;

fs::path checkpoint_dir(const fs::path& dir) { return dir / "checkpoint"; }

std::string run_csv_header() {
  return "phase,run_time [s]," + sim::diagnostics_csv_header() + '\n';
}

std::vector<fs::path> checkpoints(const fs::path& dir) {
  std::vector<fs::path> found;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(checkpoint_dir(dir), error))
    if (entry.path().extension() == ".fbck") found.push_back(entry.path());
  std::sort(found.rbegin(), found.rend());
  return found;
}

std::string new_run_id() {
  std::random_device random;
  char id[40];
  std::snprintf(id, sizeof id, "%08x%08x%08x", random(), random(), random());
  return id;
}

void write_run_checkpoint(const fs::path& dir, const sim::Case& setup, const sim::State& state,
                          const RunCheckpoint& records) {
  sim::CheckpointExtras extras;
  extras.case_toml = sim::to_toml(setup);
  extras.numbers = {{"run_step", static_cast<double>(records.run_step)},
                    {"csv_bytes", static_cast<double>(records.csv_bytes)},
                    {"run_wall", records.run_wall}};
  if (records.frames) extras.numbers["frames"] = static_cast<double>(*records.frames);
  if (records.vtk) extras.numbers["vtk"] = static_cast<double>(*records.vtk);
  extras.texts["settle"] = records.settle;
  extras.texts["run_id"] = records.run_id;
  if (!records.bubbles.empty()) extras.texts["bubbles"] = records.bubbles;
  if (!records.bubbles_error.empty()) extras.texts["bubbles_error"] = records.bubbles_error;
  std::error_code error;
  fs::create_directories(checkpoint_dir(dir), error);
  if (error)
    throw sim::CheckpointError(checkpoint_dir(dir).string() + ": cannot make the folder (" +
                               error.message() + ")");
  char name[40];
  std::snprintf(name, sizeof name, "state_%09lld.fbck", static_cast<long long>(state.step));
  sim::write_checkpoint(checkpoint_dir(dir) / name, state, extras);
  const std::vector<fs::path> all = checkpoints(dir);
  for (std::size_t i = 2; i < all.size(); ++i) fs::remove(all[i], error);
}

}  // namespace app
