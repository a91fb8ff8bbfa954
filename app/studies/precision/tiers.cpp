// `fluidbed precision CASE --out DIR`: one study of the case's bed, or, where the case names an
// experiment.ladder_bed, two: the presets on the case's bed (DIR), every other knob's ladder on
// the ladder bed tilted to the case's angle (DIR/ladders); DIR/report.md then reports both.
#include "app/studies/precision/results.h"
#include "app/studies/precision/study.h"

#include <cstdio>
#include <stdexcept>

namespace app {
namespace {

// The ladder bed as its own case file gives it (the study's --set overrides are the case's, not
// its), tilted to the case's angle.
sim::Case ladder_case(const sim::Case& bed) {
  const std::string& path = bed.experiment.ladder_bed;
  sim::Case c;
  try {
    c = sim::load_case(path);
  } catch (const sim::CaseError& e) {
    throw std::runtime_error("experiment.ladder_bed = \"" + path + "\": " + e.what() +
                             " (fix that case file, or set experiment.ladder_bed = \"\" to run "
                             "every ladder on this bed)");
  }
  c.experiment.ladder_bed.clear();
  c.column.angle_deg = bed.column.angle_deg;
  sim::derive(c);
  return c;
}

}  // namespace

int precision_study(const sim::Case& bed, const PrecisionOptions& options,
                    const std::filesystem::path& out_dir) {
  using namespace precision;
  if (bed.experiment.ladder_bed.empty()) {
    run_study(bed, options, out_dir);
    return 0;
  }
  std::vector<std::string> here, there;
  for (const std::string& k : options.knobs.empty() ? knob_names() : options.knobs)
    (k == "presets" ? here : there).push_back(k);
  sim::Case main = bed;
  main.experiment.ladder_bed.clear();
  const sim::Case small = ladder_case(bed);
  const std::filesystem::path ladder_dir = out_dir / "ladders";
  if (!here.empty())
    std::fprintf(stderr, "precision: the presets on this bed (%d particles) in %s\n",
                 bed.particles.count, out_dir.string().c_str());
  if (!there.empty())
    std::fprintf(stderr,
                 "precision: %s on the bed of %s (experiment.ladder_bed: %d particles, at %g "
                 "deg) in %s\n",
                 here.empty() ? "the ladders" : "every other ladder", small.source.c_str(),
                 small.particles.count, bed.column.angle_deg, ladder_dir.string().c_str());
  Study presets, ladders;
  if (!here.empty()) {
    PrecisionOptions o = options;
    o.knobs = here;
    presets = run_study(main, o, out_dir);
  }
  if (!there.empty()) {
    PrecisionOptions o = options;
    o.knobs = there;
    ladders = run_study(small, o, ladder_dir);
  }
  if (options.plan) {
    const Study& either = here.empty() ? ladders : presets;  // same rate and jobs in both
    const double steps = presets.planned_steps + ladders.planned_steps;
    const int jobs = std::max(1, either.jobs);
    std::printf(
        "both beds: %.3g particle steps; at %.3g particle steps/s a unit, %d at a time: %s\n",
        steps, either.plan_rate, jobs, duration_text(steps / (either.plan_rate * jobs)).c_str());
    return 0;
  }
  if (!here.empty() && !there.empty()) write_study(presets, out_dir, &ladders);
  return 0;
}

}  // namespace app
