// What `fluidbed` says when the words that must name commands do not.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace app::cli {

// CLI11 says "A subcommand is required" both for a missing and for a misspelt command. Walks the
// words that must name commands (after fluidbed, bench, experiment) and says which is wrong and
// what the choices are; "" when they are fine (options, from the first "-" on, are CLI11's).
std::string command_problem(CLI::App& cli, int argc, char** argv);

// The top level's own options and text: --mpi (into `mpi`), --version, the exit codes.
void describe_fluidbed(CLI::App& cli, bool& mpi);

}  // namespace app::cli
