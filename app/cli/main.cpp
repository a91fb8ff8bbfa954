// fluidbed: the command line. Each subcommand adds itself (app/cli/<name>.cpp); this parses the
// words, sets what every picture shares, and runs the one given.
#include "render/font.h"

#include "app/cli/command.h"
#include "app/cli/usage.h"
#include "app/run/data_paths.h"
#include "app/run/palette_file.h"
#include "app/studies/cluster/world.h"

#include <algorithm>
#include <cstdio>

namespace {

int run_command(int argc, char** argv) {
  CLI::App cli{"FluidBed: CFD-DEM simulation of inclined gas-fluidized beds"};
  bool mpi = false;  // read by main, before the parse
  app::cli::describe_fluidbed(cli, mpi);
  std::string line = "fluidbed";
  for (int i = 1; i < argc; ++i) line.append(" ").append(argv[i]);
  app::cli::Commands commands;
  app::cli::add_check(cli, commands);
  app::cli::add_run(cli, commands);
  app::cli::add_bench(cli, commands);
  app::cli::add_render(cli, commands);
  app::cli::add_ui(cli, commands);
  app::cli::add_experiment(cli, commands);
  app::cli::add_reproduce(cli, commands);
  app::cli::add_precision(cli, commands, line);
  app::cli::add_stability(cli, commands);
  app::cli::add_model_study(cli, commands, line);
  if (const std::string problem = app::cli::command_problem(cli, argc, argv); !problem.empty()) {
    std::fprintf(stderr, "error: %s\n", problem.c_str());
    return 1;
  }
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help prints and ends with 0; every other parse problem is a usage error: exit 1.
    return cli.exit(e) == 0 ? 0 : 1;
  }
  render::use_font_file(app::text_font());  // the typeface of frames and charts
  try {  // the colours of every picture: assets/palettes/palettes.toml, where installed
    app::use_palette_file();
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "error: %s (fix the file, or remove it for the built-in colours)\n",
                 e.what());
    return 2;
  }
  return app::cli::run_given(commands);
}

}  // namespace

int main(int argc, char** argv) {
  const bool mpi =
      app::cluster::launched_by_mpi() ||
      std::any_of(argv + 1, argv + argc, [](const char* a) { return std::string(a) == "--mpi"; });
  if (mpi) {
    try {
      app::cluster::join(argc, argv);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: MPI: %s\n", e.what());
      return 1;
    }
  }
  const int code = run_command(argc, argv);
  app::cluster::leave();
  return code;
}
