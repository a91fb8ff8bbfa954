#include "app/cli/command.h"

#include "app/run/data_paths.h"
#include "app/run/interrupt.h"
#include "app/studies/cluster/world.h"
#include "app/studies/interrupted.h"

#include <algorithm>
#include <cstdio>

namespace app::cli {

CLI::Option* add_case(CLI::App& c, CaseArgs& args, bool required, const char* what) {
  CLI::Option* o = c.add_option("case", args.path, what);
  if (required)
    o->required();
  else
    o->capture_default_str();
  c.add_option("--set", args.overrides, "Override a key: --set column.angle_deg=30 (repeatable)");
  return o;
}

std::optional<sim::Case> load(CaseArgs& args) {
  try {
    sim::Case setup = sim::load_case(resolve_case_path(args.path), args.overrides);
    if (!setup.source.empty()) args.path = setup.source;
    for (const std::string& warning : setup.warnings)
      std::fprintf(stderr, "%s: warning: %s\n", args.path.c_str(), warning.c_str());
    return setup;
  } catch (const sim::CaseError& e) {
    std::fprintf(stderr, "%s: %zu problem%s:\n", args.path.c_str(), e.problems().size(),
                 e.problems().size() == 1 ? "" : "s");
    for (const std::string& p : e.problems()) std::fprintf(stderr, "  %s\n", p.c_str());
    return std::nullopt;
  }
}

int run_given(const Commands& commands) {
  const auto given = std::find_if(commands.begin(), commands.end(),
                                  [](const Command& c) { return c.app->parsed(); });
  if (given == commands.end()) return 0;
  // Over MPI ranks only the commands made of units: any other would run whole on every rank.
  if (cluster::active() && !given->units) {
    std::fprintf(
        stderr,
        "error: under mpirun only `experiment ...`, `reproduce` and `precision` run (their "
        "angles and rungs are spread over the ranks); run this command without mpirun\n");
    return 1;
  }
  try {
    // The studies: a signal stops them between two steps (run installs its own handlers).
    if (given->units || given->app->get_name() == "model-study") install_interrupt_handlers();
    return given->run();
  } catch (const StudyInterrupted& e) {
    std::fprintf(
        stderr,
        "\n%s: interrupted (signal %d); its report is not written. Run it again (`fluidbed "
        "precision ... --resume` reuses the units it finished)\n",
        given->app->get_name().c_str(), e.signal());
    return interrupted_exit_code(e.signal());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}

}  // namespace app::cli
