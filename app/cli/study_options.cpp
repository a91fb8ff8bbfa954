#include "app/cli/study_options.h"

#include "app/studies/cluster/world.h"
#include "app/studies/precision/measured_presets.h"

#include <algorithm>
#include <cstdio>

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
  c.add_flag("--force", a.force,
             "Into a folder holding an earlier study: move it aside into DIR/previous_run_N/");
}

StudyFolder open_study_folder(const std::filesystem::path& out, bool force, bool resume) {
  StudyFolder f;
  if (cluster::active() && cluster::rank() != 0) return f;
  try {
    const DirectoryMode mode = resume  ? DirectoryMode::resume
                               : force ? DirectoryMode::force
                                       : DirectoryMode::fresh;
    f.folder = std::make_unique<RunDirectory>(out, mode, FolderOf::study);
    if (!f.folder->moved_to().empty())
      std::fprintf(stderr, "moved the earlier study in %s into %s\n", out.c_str(),
                   f.folder->moved_to().c_str());
  } catch (const RunDirectoryError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    f.exit_code = e.exit_code();
  }
  return f;
}

int run_study(StudyArgs& a, Study study) {
  const std::optional<sim::Case> setup = load(a.bed);
  if (!setup) return 2;
  options_from_case(a, *setup);
  const StudyFolder folder = open_study_folder(a.out, a.force, false);
  if (folder.exit_code != 0) return folder.exit_code;
  return study(*setup, a.options, a.out);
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
