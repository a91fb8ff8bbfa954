// What the experiment files share (app/experiments/*.cpp; not for outside use): the start of an
// experiment's run, the choice of sweep and run from the options, and each experiment's section
// of the report, which `reproduce` puts together.
#pragma once

#include "sim/case.h"
#include "sim/run_start.h"

#include "app/studies/experiments.h"
#include "app/studies/experiments/report.h"

#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace app::detail {

// A bed poured and settled in the column tilted to angle_deg, with the coupled gas switched on at
// `velocity`: where every experiment's run starts. particles.seed is the case's plus seed_offset.
struct GasRun {
  sim::Case c;
  sim::State state;
  sim::SettleReport settle;
  double settled_height = 0;  // m, before the gas went on
  double t0 = 0;              // s, simulated time when the gas went on
  std::int64_t steps_for(double seconds) const {
    return std::max<std::int64_t>(1, std::llround(seconds / state.dt));
  }
};

GasRun start_gas_run(const sim::Case& bed, double angle_deg, double velocity,
                     std::uint64_t seed_offset = 0);

// The defluidization sweep on a running bed (run.c's angle): fluidize, then hold each level; the
// u_mf fit and the correlations as run_umf_sweep gives them.
UmfAngle sweep_bed(GasRun& run, const UmfSweep& sweep, bool progress);

// The sweep and the runs at the bubbling velocity the options ask for: the case's [experiment]
// section, or the quick ones; `seeds` pourings unless the command line gave a number.
UmfSweep umf_sweep(const sim::Case& bed, const ExperimentOptions& options);
FluidizedRun fluidized_run(const sim::Case& bed, const ExperimentOptions& options, int seeds);
int mixing_seeds(const sim::Case& bed, const ExperimentOptions& options);

// Every angle of the options at the bubbling velocity (run_fluidized at profile_heights(bed)).
std::vector<FluidizedAngle> run_all_fluidized(const sim::Case& bed,
                                              const ExperimentOptions& options,
                                              const FluidizedRun& run);

// An experiment on the runs at the bubbling velocity: every angle with `seeds` pourings, then
// `section(report, results, run)` writes its part of results.json and report.md.
template <class Section>
int fluidized_experiment(const sim::Case& bed, const ExperimentOptions& options,
                         const std::filesystem::path& out_dir, int seeds, const char* title,
                         const char* what, Section section);

// --- The sections of the report (each writes its part of results.json and report.md) ---

void umf_section(Report& r, const ExperimentOptions& options, const UmfSweep& sweep,
                 const std::vector<UmfAngle>& results);
void print_umf(const std::vector<UmfAngle>& results);

// The u_mf sweep of every angle over `seeds` pourings (particles.seed, +1, ...), the units
// (angle, pouring) run `jobs` at a time; umf_seeds: experiment.umf_seeds (--quick: 1).
std::vector<UmfPourings> run_umf_pourings(const sim::Case& bed, const ExperimentOptions& options,
                                          const UmfSweep& sweep, int seeds);
int umf_seeds(const sim::Case& bed, const ExperimentOptions& options);
// The table of the read-outs over the pourings, each with its spread and the error bar's terms
// (results.json "umf_pourings").
void umf_pourings_section(Report& r, const std::vector<UmfPourings>& angles);
void print_umf_pourings(const std::vector<UmfPourings>& angles);

nlohmann::json run_json(const FluidizedRun& run);
void describe_run(std::ostringstream& md, const FluidizedRun& run);

void bubbles_section(Report& r, const sim::Case& bed, const std::vector<FluidizedAngle>& results);

void profiles_report(Report& r, const std::vector<const FluidizedAngle*>& results, double diameter);

struct FractionResult {
  double angle_deg = 0, fraction = 0, mean_vertical = 0;
};

// u_mf of the vertical bed for the fluidized fraction: given, else Ergun with eps_mf = 0.45.
std::pair<double, std::string> fraction_threshold(const sim::Case& bed,
                                                  const ExperimentOptions& options);
std::vector<FractionResult> fraction_section(Report& r, const std::vector<FluidizedAngle>& results,
                                             double umf0, const std::string& umf_source);

struct MixingSummary {
  double angle_deg = 0;
  double dm_plateau = 0, dm_spread = 0, dm_random = 0, lacey_plateau = 0, lacey_spread = 0;
  double particles_per_box = 0, lacey_particles_per_cell = 0;
  double dm_rise = 0;   // mean over the pourings of DM(fourth quarter) - DM(third quarter)
  bool rising = false;  // that rise exceeds the spread (or 0.05 with one pouring): no plateau yet
  int seeds = 0;
};

// The best-mixed angle by one index, and its lead over the next against their combined spread.
struct MixingRanking {
  double angle_deg = 0, next_angle_deg = 0;
  double best = 0, next = 0;  // the index at the two angles
  double margin = 0;          // best - next
  double spread = 0;          // hypot of their pouring-to-pouring sd; NaN with one pouring
};

struct MixingReport {
  std::vector<MixingSummary> angles;
  std::optional<MixingRanking> by_dm, by_lacey;  // with two angles or more
};

MixingReport mixing_section(Report& r, const std::vector<FluidizedAngle>& results,
                            const FluidizedRun& run);

// --- Template definitions ---

template <class Section>
int fluidized_experiment(const sim::Case& bed, const ExperimentOptions& options,
                         const std::filesystem::path& out_dir, int seeds, const char* title,
                         const char* what, Section section) {
  std::filesystem::create_directories(out_dir);
  const FluidizedRun run = fluidized_run(bed, options, seeds);
  Report r = make_report(bed, out_dir);  // before the runs: a bad reference.toml fails at once
  const auto wall0 = Clock::now();
  const auto results = run_all_fluidized(bed, options, run);
  r.md << "# " << title << "\n\n";
  describe_bed(r.md, bed, options.quick);
  describe_run(r.md, run);
  section(r, results, run);
  r.json["run"] = run_json(run);
  finish_report(r, bed, options, seconds_since(wall0), what);
  return 0;
}

}  // namespace app::detail
