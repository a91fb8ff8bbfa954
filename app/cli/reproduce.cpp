// fluidbed reproduce [CASE]: every result of the paper on one bed, one report
// (app/studies/experiments.h).
#include "app/cli/study_options.h"

#include <memory>

namespace app::cli {

void add_reproduce(CLI::App& cli, Commands& out) {
  auto a = std::make_shared<StudyArgs>();
  a->out = "out/reproduce";
  a->bed.path.clear();
  CLI::App* c = cli.add_subcommand("reproduce",
                                   "Every result of the paper (Chaikittisilp et al. 2006) "
                                   "on one bed: DIR/report.md + results.json");
  c->add_option("case", a->bed.path,
                "Case file (default cases/default/case.toml; --quick: "
                "cases/umf_quick/case.toml)");
  add_study_options(*c, *a,
                    "Reduced: the 2,000-particle bed, 8 u_mf levels of 0.3 s, 1.5 s at 4 m/s, 2 "
                    "pourings (CI)");
  add_seeds(*c, *a, "Pourings per angle (default experiment.seeds; --quick 2)");
  add_umf(*c, *a);
  out.push_back({c,
                 [a] {
                   if (a->bed.path.empty())
                     a->bed.path =
                         a->options.quick ? "cases/umf_quick/case.toml" : "cases/default/case.toml";
                   return run_study(*a, reproduce);
                 },
                 true});
}

}  // namespace app::cli
