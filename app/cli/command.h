// One subcommand of `fluidbed`: the options it adds to the parser and what it does once parsed.
// Each app/cli/<name>.cpp adds its own (add_<name>); main.cpp parses and runs the one given.
#pragma once

#include "sim/case.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace app::cli {

struct Command {
  CLI::App* app = nullptr;   // the subcommand's parser (parsed() once given)
  std::function<int()> run;  // its work, to an exit code (an exception: "error: ...", exit 1)
  bool units = false;  // made of units that MPI ranks share (experiments, reproduce, precision)
};
using Commands = std::vector<Command>;

// A subcommand's CASE and its --set overrides.
struct CaseArgs {
  std::string path = "cases/default/case.toml";
  std::vector<std::string> overrides;
};

// Adds CASE (a positional, required or defaulting to cases/default) and --set to `c`.
CLI::Option* add_case(CLI::App& c, CaseArgs& args, bool required,
                      const char* what = "Case: a TOML file, or a folder holding case.toml");

// Loads args' case: its problems printed (and nullopt: exit 2), else its warnings printed and
// args.path set to the file as found (a folder: its case.toml).
std::optional<sim::Case> load(CaseArgs& args);

// Runs the command that was parsed (0 when none was): refused under MPI ranks unless it is made of
// units; an exception it throws is reported as "error: ..." and exit 1.
int run_given(const Commands& commands);

// The subcommands, in the order `fluidbed --help` lists them.
void add_check(CLI::App& cli, Commands& out);
void add_run(CLI::App& cli, Commands& out);
void add_bench(CLI::App& cli, Commands& out);  // bench dem, cfd-dem, render, ui
void add_render(CLI::App& cli, Commands& out);
void add_ui(CLI::App& cli, Commands& out);
void add_experiment(CLI::App& cli, Commands& out);  // experiment umf, profiles, ...
void add_reproduce(CLI::App& cli, Commands& out);
// command_line: the words as typed, kept in the study's report.
void add_precision(CLI::App& cli, Commands& out, const std::string& command_line);
void add_stability(CLI::App& cli, Commands& out);
void add_model_study(CLI::App& cli, Commands& out, const std::string& command_line);

}  // namespace app::cli
