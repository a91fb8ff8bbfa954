// fluidbed stability CASE: the stability map against what `check` says
// (app/studies/precision/stability.h).
#include "app/studies/precision/stability.h"

#include "app/cli/command.h"

#include <filesystem>
#include <memory>

namespace app::cli {

namespace {

struct StabilityArgs {
  CaseArgs bed;
  StabilityOptions options;
  std::filesystem::path out = "out/stability";
};

}  // namespace

void add_stability(CLI::App& cli, Commands& out) {
  auto a = std::make_shared<StabilityArgs>();
  CLI::App* c = cli.add_subcommand(
      "stability",
      "The stability map (dt x stiffness x restitution, gas_every x U) against what check says");
  c->add_option("case", a->bed.path, "Case (a TOML file, or a folder holding case.toml): the bed")
      ->required();
  c->add_option("--out", a->out, "Output folder")->capture_default_str();
  c->add_option("--set", a->bed.overrides, "Override a key (repeatable)");
  c->add_flag("--quick", a->options.quick, "A coarse grid, short runs (CI)");
  c->add_flag("!--no-progress", a->options.progress, "No line per point");
  out.push_back({c, [a] {
                   const std::optional<sim::Case> setup = load(a->bed);
                   return setup ? stability_map(*setup, a->options, a->out) : 2;
                 }});
}

}  // namespace app::cli
