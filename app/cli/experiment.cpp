// fluidbed experiment umf | profiles | bubbles | fraction | mixing CASE: the paper's experiments
// one by one (app/studies/experiments.h), each into its own report.
#include "app/cli/study_options.h"

#include <memory>

namespace app::cli {

namespace {

using Experiment = Study;

}  // namespace

void add_experiment(CLI::App& cli, Commands& out) {
  auto a = std::make_shared<StudyArgs>();
  a->out = "out/umf";
  CLI::App* experiment = cli.add_subcommand("experiment", "The paper's experiments, one by one");
  experiment->require_subcommand(1);
  const auto add = [&](const char* name, const char* what, const char* quick_help, Experiment run) {
    CLI::App* e = experiment->add_subcommand(name, what);
    e->add_option("case", a->bed.path, "Case (a TOML file, or a folder holding case.toml): the bed")
        ->required();
    add_study_options(*e, *a, quick_help);
    out.push_back({e, [a, run] { return run_study(*a, run); }, true});
    return e;
  };
  add("umf", "Defluidization sweep per angle: dP against U, u_mf, eps_mf, plateau (paper Fig. 2)",
      "Reduced sweep (8 levels of 0.3 s) for CI", experiment_umf);
  CLI::App* profiles =
      add("profiles", "Time-averaged particle velocities against Y at 3 heights (paper Figs. 4, 5)",
          "1.3 s sampled (CI)", experiment_profiles);
  CLI::App* bubbles =
      add("bubbles", "Where the voids rise at 4 m/s, and what they are (paper Fig. 3)",
          "1.3 s sampled (CI)", experiment_bubbles);
  CLI::App* fraction = add(
      "fraction", "Vertical gas velocity across the bed and the fluidized fraction (Figs. 6, 7)",
      "1.3 s sampled (CI)", experiment_fraction);
  add_umf(*fraction, *a);
  CLI::App* mixing =
      add("mixing", "DM (paper Eq. 15) and Lacey index against time, several pourings (Fig. 9)",
          "1.5 s of gas, 2 pourings (CI)", experiment_mixing);
  add_seeds(*mixing, *a, "Pourings per angle (default experiment.seeds; --quick 2)");
  for (CLI::App* e : {bubbles, profiles, fraction})
    add_seeds(*e, *a, "Pourings per angle, pooled (default 1)");
}

}  // namespace app::cli
