// The options the experiments and `reproduce` share: the angles, the output folder, --quick, the
// angles run at once, the pourings and the measured u_mf.
#pragma once

#include "app/cli/command.h"
#include "app/run/run_directory.h"
#include "app/studies/experiments.h"

#include <filesystem>
#include <memory>
#include <vector>

namespace app::cli {

struct StudyArgs {
  CaseArgs bed;
  ExperimentOptions options;
  std::filesystem::path out;
  bool force = false;                       // --force: an earlier study there is moved aside
  std::vector<CLI::Option*> angle_options;  // --angles of each subcommand
};

// --angles, --out, --set, --quick (what it reduces: quick_help), --jobs, --no-progress.
void add_study_options(CLI::App& c, StudyArgs& a, const char* quick_help);
// --seeds (pourings per angle) and --umf (the vertical bed's u_mf for the fluidized fraction).
void add_seeds(CLI::App& c, StudyArgs& a, const char* what);
void add_umf(CLI::App& c, StudyArgs& a);

// The study's output folder, locked while it runs (app/run/run_directory.h, with study_outputs()):
// a folder holding an earlier study is refused unless `force` (moved aside into
// DIR/previous_run_N/) or `resume`. In an MPI world only rank 0 takes it (the one that writes).
struct StudyFolder {
  std::unique_ptr<RunDirectory> folder;  // null on the other ranks
  int exit_code = 0;                     // != 0: refused (the reason printed)
};
StudyFolder open_study_folder(const std::filesystem::path& out, bool force, bool resume);

// A study of the paper's experiments: loads the case (exit 2 on its problems), takes its options
// (options_from_case) and the output folder (open_study_folder), then runs `study`.
using Study = int (*)(const sim::Case&, const ExperimentOptions&, const std::filesystem::path&);
int run_study(StudyArgs& a, Study study);

// From the case: its experiment.angles unless --angles was given; the measured u_mf bias of its
// fidelity (docs/precision/presets.toml).
void options_from_case(StudyArgs& a, const sim::Case& setup);

}  // namespace app::cli
