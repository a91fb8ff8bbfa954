#include "app/cli/usage.h"

#include "app/run/version.h"

namespace app::cli {

namespace {

// The names of an app's subcommands: "check, run, bench, ...".
std::string command_names(const CLI::App& app) {
  std::string names;
  for (const CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; }))
    names += (names.empty() ? "" : ", ") + c->get_name();
  return names;
}

}  // namespace

std::string command_problem(CLI::App& cli, int argc, char** argv) {
  CLI::App* at = &cli;
  std::string path = "fluidbed";
  for (int i = 1; i < argc && at->get_require_subcommand_min() > 0; ++i) {
    const std::string word = argv[i];
    if (word.starts_with("-")) return "";
    CLI::App* next = nullptr;
    for (CLI::App* c : at->get_subcommands([](const CLI::App*) { return true; }))
      if (c->check_name(word)) next = c;
    if (!next)
      return path + ": unknown command '" + word + "'; commands are: " + command_names(*at) + " (" +
             path + " --help)";
    at = next;
    path += " " + word;
  }
  if (at->get_require_subcommand_min() > 0)
    return path + " needs a command: " + command_names(*at) + " (" + path + " --help)";
  return "";
}

void describe_fluidbed(CLI::App& cli, bool& mpi) {
  cli.require_subcommand(1);
  cli.add_flag("--mpi", mpi,
               "Join an MPI world even where the launcher is not recognised (mpirun and srun "
               "are): the experiments' angles run as units over its ranks");
  cli.set_version_flag("--version", version_line(), "Print the version, git commit and build type");
  cli.footer(
      "Exit codes: 0 done; 1 usage (an unknown command or option, a folder holding a previous "
      "run); 2 a bad case file, --set or initial-state file; 3 the run blew up; 4 a write failed "
      "or the output folder is in use; 130, 143 stopped by SIGINT, SIGTERM (checkpointed).");
}

}  // namespace app::cli
