// `fluidbed model-study CASE --out DIR`: the knobs the paper leaves unstated (its Table 1: the
// cross-section, the front and back walls, the top, how the gas comes on, the packing, the
// tangential stiffness at its dt), each setting run on the case's bed at one angle over several
// pourings, and judged against the paper's 0-degree observations: the u_mf sweep's held levels
// (lid or walls), dP above u_mf against the weight, u_mf by each read-out, the settled bed, and
// the regime at the bubbling velocity. Reported as sensitivity (what each knob moves), not as
// error. Writes DIR/results.json, DIR/report.md and DIR/dp_over_weight.png.
#pragma once

#include "sim/case.h"

#include "app/studies/experiments.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace app {

// One setting of the unstated knobs: --set overrides applied to the case, in order.
struct ModelSetting {
  std::string name;  // "tall+ramp"
  std::string what;  // one line for the report
  std::vector<std::string> overrides;
};

// The built-in settings, in the report's order (the first is the case as it is).
const std::vector<ModelSetting>& model_settings();

struct ModelStudyOptions {
  std::vector<std::string> settings;  // names from model_settings(); empty: all
  int seeds = 3;                      // pourings per setting (particles.seed, +1, ...)
  int jobs = 0;                       // units run at once; 0: one per core
  double angle_deg = 0;               // the paper's observations are at 0 degrees
  bool quick = false;                 // the quick u_mf sweep and a short bubbling run (CI)
  bool progress = true;
};

// What one pouring of one setting gave.
struct ModelUnit {
  std::string setting;
  std::uint64_t seed = 0;
  UmfAngle sweep;            // the 0-degree u_mf sweep, its read-outs and held levels
  int lid_levels = 0;        // held levels with the bed against the lid
  int wall_levels = 0;       // held levels carried by the walls (no lid contact)
  double plateau_worst = 0;  // largest |dP / (W cos) - 1| over the levels above 1.15 u_mf
  int plateau_levels = 0;    // how many levels that is
  int snapshots = 0;         // the bubbling run's analysed snapshots, and their kinds:
  int none = 0, bubbles = 0, slugs = 0, plugs = 0;
  double wall_seconds = 0;
};

// Runs every setting x pouring; returns 0. Throws std::invalid_argument for an unknown setting
// (naming the known ones) and sim::CaseError for a setting the case refuses.
// The report (model_study_report.cpp): results.json, report.md and the dP-U figure, one row per
// setting over its pourings.
void write_model_study(const sim::Case& bed, const std::vector<ModelSetting>& settings,
                       const std::vector<ModelUnit>& units, const ModelStudyOptions& options,
                       const std::filesystem::path& out_dir, const std::string& command,
                       double wall_seconds, int jobs);

// case_file and overrides: the bed as the command line gave it; each setting's overrides follow.
int model_study(const std::string& case_file, const std::vector<std::string>& overrides,
                const ModelStudyOptions& options, const std::filesystem::path& out_dir,
                const std::string& command);

}  // namespace app
