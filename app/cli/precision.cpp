// fluidbed precision CASE: the speed-against-error study (app/studies/precision/study.h).
#include "app/cli/command.h"
#include "app/cli/study_options.h"
#include "app/studies/precision/study.h"

#include <filesystem>
#include <memory>

namespace app::cli {

namespace {

struct PrecisionArgs {
  CaseArgs bed;
  PrecisionOptions options;
  std::filesystem::path out = "out/precision";
  std::string command;  // the command line, kept in the report
  bool force = false;
};

}  // namespace

void add_precision(CLI::App& cli, Commands& out, const std::string& command_line) {
  auto a = std::make_shared<PrecisionArgs>();
  a->command = command_line;
  PrecisionOptions& o = a->options;
  CLI::App* c = cli.add_subcommand(
      "precision",
      "Speed against error: every fidelity knob's ladder, DIR/report.md + results.json + "
      "presets.toml");
  c->add_option("case", a->bed.path, "Case (a TOML file, or a folder holding case.toml): the bed")
      ->required();
  c->add_option("--out", a->out, "Output folder")->capture_default_str();
  c->add_option("--set", a->bed.overrides, "Override a key (repeatable)");
  c->add_flag("--quick", o.quick, "Short ladders and phases, 2 pourings (CI)");
  c->add_option("--knobs", o.knobs,
                "Knobs to step (default all): dt, stiffness, tangential, cells, gas_every, "
                "protocol, drag, skin, presets")
      ->delimiter(',');
  c->add_option("--jobs", o.jobs, "Units run at once (default: one per core)")
      ->check(CLI::Range(1, 64));
  c->add_option("--seeds", o.seeds, "Pourings (default 3; --quick 2)")->check(CLI::Range(1, 100));
  c->add_flag("!--no-progress", o.progress, "No line per finished unit");
  c->add_flag("--report-only", o.report_only,
              "Rewrite DIR's report from its results.json (same case, knobs, --quick)");
  c->add_flag("--plan", o.plan,
              "Print the units, their simulated time and particle steps, how many of their "
              "pourings DIR/units holds finished (what --resume reuses), and the estimated wall "
              "time; run nothing");
  c->add_option("--rate", o.rate,
                "Particle steps per second of one unit, for --plan (default 3.9e6: the "
                "committed studies' median)")
      ->check(CLI::PositiveNumber);
  c->add_flag("--resume", o.resume,
              "Reuse the units an interrupted run of the same options finished "
              "(DIR/units), run the rest");
  c->add_flag("--force", a->force,
              "Into a folder holding an earlier study: move it aside into DIR/previous_run_N/");
  out.push_back({c,
                 [a] {
                   const std::optional<sim::Case> setup = load(a->bed);
                   if (!setup) return 2;
                   a->options.command = a->command;
                   if (a->options.plan) return precision_study(*setup, a->options, a->out);
                   const StudyFolder folder = open_study_folder(
                       a->out, a->force, a->options.resume || a->options.report_only);
                   if (folder.exit_code != 0) return folder.exit_code;
                   return precision_study(*setup, a->options, a->out);
                 },
                 true});
}

}  // namespace app::cli
