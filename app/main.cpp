// fluidbed: command-line entry. Parses the command line, then checks, runs or benchmarks a case.
#include "sim/case.h"

#include "app/bench.h"
#include "app/headless.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>

namespace {

sim::Case load_or_report(const std::string& path, const std::vector<std::string>& overrides,
                         bool& ok) {
  try {
    ok = true;
    return sim::load_case(path, overrides);
  } catch (const sim::CaseError& e) {
    std::fprintf(stderr, "%s: %zu problem%s:\n", path.c_str(), e.problems().size(),
                 e.problems().size() == 1 ? "" : "s");
    for (const std::string& p : e.problems()) std::fprintf(stderr, "  %s\n", p.c_str());
    ok = false;
    return {};
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"FluidBed: CFD-DEM simulation of inclined gas-fluidized beds"};
  cli.require_subcommand(1);
  std::vector<std::string> overrides;
  std::string case_path = "cases/default/case.toml";

  CLI::App* check =
      cli.add_subcommand("check", "Validate a case and print it with derived numbers");
  check->add_option("case", case_path, "Case file (TOML)")->required();
  check->add_option("--set", overrides, "Override a key: --set column.angle_deg=30 (repeatable)");

  app::RunOptions run_options;
  CLI::App* run = cli.add_subcommand("run", "Pour, settle and run a case headless");
  run->add_option("case", case_path, "Case file (TOML)")->required();
  run->add_option("--out", run_options.out_dir, "Output folder")->capture_default_str();
  run->add_option("--set", overrides, "Override a key (repeatable)");
  run->add_flag("!--no-progress", run_options.progress, "No progress line");

  CLI::App* bench = cli.add_subcommand("bench", "Benchmarks");
  bench->require_subcommand(1);
  app::BenchOptions bench_options;
  CLI::App* bench_dem = bench->add_subcommand("dem", "DEM kernel speed on the settled bed");
  bench_dem->add_option("case", case_path, "Case file (TOML)")->capture_default_str();
  bench_dem->add_option("--set", overrides, "Override a key (repeatable)");
  bench_dem->add_option("--steps", bench_options.steps, "Steps per row")->capture_default_str();
  bench_dem->add_option("--threads", bench_options.threads, "Thread counts (default 1 2)");
  bench_dem->add_flag("--json", bench_options.json, "Print one JSON object");
  CLI::App* bench_cfd =
      bench->add_subcommand("cfd-dem", "Coupled gas + DEM speed on the default bed");
  bench_cfd->add_option("case", case_path, "Case file (TOML)")->capture_default_str();
  bench_cfd->add_option("--set", overrides, "Override a key (repeatable)");
  bench_cfd->add_option("--steps", bench_options.steps, "Steps per row")->capture_default_str();
  bench_cfd->add_option("--threads", bench_options.threads, "Thread counts (default 1 2)");
  bench_cfd->add_flag("--json", bench_options.json, "Print one JSON object");

  CLI11_PARSE(cli, argc, argv);

  bool ok = false;
  const sim::Case setup = load_or_report(case_path, overrides, ok);
  if (!ok) return 2;
  try {
    if (check->parsed()) {
      std::cout << "# " << case_path << ": OK\n"
                << sim::to_toml(setup) << "\n"
                << sim::describe_derived(setup);
      return 0;
    }
    if (run->parsed()) return app::run_headless(setup, run_options);
    if (bench_dem->parsed()) return app::bench_dem(setup, bench_options);
    if (bench_cfd->parsed()) return app::bench_cfd_dem(setup, bench_options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
