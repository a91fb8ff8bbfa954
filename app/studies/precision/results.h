// What the speed-against-error study measured, as the report writer reads it: the quantities of
// interest, each rung's values over the pourings, its errors against its ladder's most resolved
// rung, and its cost.
#pragma once

#include "sim/case.h"

#include "app/studies/precision/ladders.h"
#include "app/studies/precision/measure.h"
#include "app/studies/precision/options.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace app::precision {

// One quantity of one rung against its ladder's truth rung, paired by pouring.
struct QuantityError {
  int n = 0;              // pourings with both values finite
  double rung_mean = 0;   // mean over those pourings
  double truth_mean = 0;  // the truth rung's mean over the same pourings
  double delta = 0;       // mean of the paired differences (rung - truth)
  double delta_se = 0;    // its standard error over the pourings (NaN with one)
  double spread = 0;      // the truth rung's pouring-to-pouring standard deviation (NaN with one)
  double error = 0;       // |delta| (absolute) or |delta| / |truth_mean|
  // The 95% half-width of delta, t_0.975(n - 1) delta_se (NaN with one pouring), and the same as
  // a relative (or absolute) error, as `error` is.
  double delta_ci = 0, error_ci = 0;
  bool beyond_spread = false;  // |delta| > spread (deterministic quantities: spread 0)
  // |delta| > delta_ci: the pourings resolve the difference (a quantity the pouring does not
  // change, delta_se = 0: any difference). Unknown with one pouring: true, as before the test.
  bool resolved = true;
};

// One quantity of a rung's pourings against the truth rung's, paired by pouring (the pourings
// where both are finite): the mean difference, its standard error and 95% half-width, the truth's
// spread, and whether the difference is beyond the spread and resolved.
QuantityError paired_error(const std::vector<UnitResult>& rung,
                           const std::vector<UnitResult>& truth, const QuantityDef& q);

struct RungResult {
  Rung rung;
  int unit = 0;                       // index of the settings it ran (shared by equal rungs)
  std::vector<UnitResult> pourings;   // one per pouring
  double cost = 0;                    // wall s per simulated s of the gas phases, median
  double particle_steps_per_s = 0;    // median
  double gas_wall = 0;                // wall s of the gas phases, median
  std::vector<QuantityError> errors;  // per quantities()
  double score = 0;     // the largest error beyond the pouring spread (restitution spread left out)
  bool pareto = false;  // on the front of cost against score (fidelity knobs only)
  int failed = 0;       // pourings that stopped (a blow-up): such a rung is never on the front
};

struct Study {
  sim::Case bed;
  PrecisionOptions options;
  PhasePlan plan;
  int pourings = 0;
  int jobs = 1;
  std::vector<RungResult> rungs;
  int units = 0;            // distinct settings run
  double wall_seconds = 0;  // of this run
  // When the units ran, and the build that ran them (--report-only keeps the earlier run's);
  // redrawn: the day the report was written again from results.json (empty for a run).
  std::string date;
  nlohmann::json build;
  std::string redrawn;
  int resumed = 0;  // unit x pourings read from DIR/units (--resume), not run
  // Per quantity (in the order of quantities()): the pouring-to-pouring SD pooled over the study's
  // distinct settings (NaN with none). With 2-3 pourings one rung's own spread is too rough to
  // judge an error by; presets.toml quotes this one.
  std::vector<double> spread;
  bool self_check = true;       // the skin ladder within the pouring spread
  std::string self_check_note;  // what failed, if it did
  double planned_steps = 0;     // particle steps of every unit x pouring and reference bed
  double plan_rate = 0;         // particle steps/s a unit the plan assumes (--rate, kPlanRate)
};

// One study of one bed (app/precision/study.cpp): runs it (or, with options.plan, prints its plan
// and runs nothing; with options.report_only, reads DIR/results.json), writes its files, returns
// what it measured.
Study run_study(const sim::Case& bed, const PrecisionOptions& options,
                const std::filesystem::path& out_dir);

// "12 min", "2.3 h": a wall time as the plan prints it.
std::string duration_text(double seconds);

// Writes results.json, report.md (with its figures) and presets.toml into dir. With `ladders`
// (the study of the case's experiment.ladder_bed, in dir/ladders), the report adds that study's
// front, figures and ladders, and splits the gap to the paper with its protocol and drag rungs.
void write_study(const Study& study, const std::filesystem::path& dir,
                 const Study* ladders = nullptr);

}  // namespace app::precision
