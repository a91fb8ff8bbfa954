// fluidbed check [CASE] [--set ...] [--keys]: validate a case and print it with its derived numbers
// (and what its fidelity preset measured), or every case key as a Markdown table.
#include "sim/parameters.h"

#include "app/cli/command.h"
#include "app/studies/precision/measured_presets.h"

#include <iostream>
#include <memory>

namespace app::cli {

namespace {

struct CheckArgs {
  CaseArgs bed;
  bool keys = false;
};

int run_check(CheckArgs& a) {
  if (a.keys) {
    std::cout << sim::parameter_table_markdown();
    return 0;
  }
  const std::optional<sim::Case> setup = load(a.bed);
  if (!setup) return 2;
  std::cout << "# " << a.bed.path << ": OK\n"
            << sim::to_toml(*setup) << "\n"
            << sim::describe_derived(*setup) << "\n"
            << measured_preset_summary(*setup) << "\n";
  return 0;
}

}  // namespace

void add_check(CLI::App& cli, Commands& out) {
  auto a = std::make_shared<CheckArgs>();
  CLI::App* c = cli.add_subcommand("check", "Validate a case and print it with derived numbers");
  add_case(*c, a->bed, false);
  c->add_flag("--keys", a->keys,
              "Print every case key (type, default, unit, allowed values) as a Markdown table");
  out.push_back({c, [a] { return run_check(*a); }});
}

}  // namespace app::cli
