#include "app/cli/study_options.h"

#include "app/studies/precision/measured_presets.h"

#include <algorithm>

namespace app::cli {

void add_study_options(CLI::App& c, StudyArgs& a, const char* quick_help) {
  a.angle_options.push_back(c.add_option("--angles", a.options.angles,
                                         "Angles, degrees (default: the case's experiment.angles)")
                                ->delimiter(',')
                                ->check(CLI::Range(0.0, 90.0)));
  c.add_option("--out", a.out, "Output folder")->capture_default_str();
  c.add_option("--set", a.bed.overrides, "Override a key (repeatable)");
  c.add_flag("--quick", a.options.quick, quick_help);
  c.add_option("--jobs", a.options.jobs,
               "Angles run at once, threads split between them (default: one per core)")
      ->check(CLI::Range(1, 64));
  c.add_flag("!--no-progress", a.options.progress, "No progress line");
}

void add_seeds(CLI::App& c, StudyArgs& a, const char* what) {
  c.add_option("--seeds", a.options.seeds, what)->check(CLI::Range(1, 100));
}

void add_umf(CLI::App& c, StudyArgs& a) {
  c.add_option("--umf", a.options.umf,
               "u_mf of the vertical bed for the fluidized fraction, m/s (default: Ergun with "
               "eps_mf 0.45; reproduce: the measured one)")
      ->check(CLI::Range(0.001, 100.0));
}

void options_from_case(StudyArgs& a, const sim::Case& setup) {
  const bool given = std::any_of(a.angle_options.begin(), a.angle_options.end(),
                                 [](const CLI::Option* o) { return o->count() > 0; });
  if (!given) a.options.angles = setup.experiment.angles;
  a.options.umf_dt_bias = measured_umf_bias(setup);
}

}  // namespace app::cli
