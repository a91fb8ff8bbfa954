// fluidbed bench dem | cfd-dem | render | ui: the benchmarks (figures printed, or one JSON
// object with --json).
#include "app/run/bench.h"

#include "app/cli/command.h"
#include "app/run/rerender.h"
#include "app/ui/window.h"

#include <memory>

namespace app::cli {

namespace {

struct BenchArgs {
  CaseArgs bed;
  BenchOptions options;
  RenderBenchOptions render;
  std::vector<std::string> ui_cases = {"cases/demo/case.toml", "cases/demo_5k/case.toml",
                                       "cases/default/case.toml"};
  double ui_seconds = 10;
  bool ui_json = false;
};

// The steps, threads and --json of bench dem and bench cfd-dem.
void add_kernel_options(CLI::App& c, BenchArgs& a) {
  add_case(c, a.bed, false);
  c.add_option("--steps", a.options.steps, "Steps per row")->capture_default_str();
  c.add_option("--threads", a.options.threads, "Thread counts (default 1 2)");
  c.add_flag("--json", a.options.json, "Print one JSON object");
}

// One subcommand that loads its case and runs `bench` on it.
template <class F>
Command on_case(CLI::App* c, const std::shared_ptr<BenchArgs>& a, F bench) {
  return {c, [a, bench] {
            const std::optional<sim::Case> setup = load(a->bed);
            return setup ? bench(*setup, *a) : 2;
          }};
}

int run_bench_ui(BenchArgs& a) {
  std::vector<sim::Case> cases;
  for (const std::string& path : a.ui_cases) {
    CaseArgs one{path, a.bed.overrides};
    const std::optional<sim::Case> setup = load(one);
    if (!setup) return 2;
    cases.push_back(*setup);
  }
  return bench_ui(cases, a.ui_seconds, a.ui_json);
}

}  // namespace

void add_bench(CLI::App& cli, Commands& out) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* bench = cli.add_subcommand("bench", "Benchmarks");
  bench->require_subcommand(1);

  CLI::App* dem = bench->add_subcommand("dem", "DEM kernel speed on the settled bed");
  add_kernel_options(*dem, *a);
  out.push_back(
      on_case(dem, a, [](const sim::Case& s, BenchArgs& b) { return bench_dem(s, b.options); }));

  CLI::App* cfd = bench->add_subcommand("cfd-dem", "Coupled gas + DEM speed on the default bed");
  add_kernel_options(*cfd, *a);
  cfd->add_option("--repeat", a->options.repeat,
                  "Runs per row from the same state; the fastest is reported")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cfd->add_option("--dt", a->options.dts, "Time steps to measure, s (default: case dt and 7.5e-5)")
      ->check(CLI::PositiveNumber);
  cfd->add_option("--gas-beside", a->options.gas_beside,
                  "On 2+ threads, solve the gas beside the next step's pair forces (as run does); "
                  "false: after each step (the same bits)")
      ->capture_default_str();
  out.push_back(on_case(
      cfd, a, [](const sim::Case& s, BenchArgs& b) { return bench_cfd_dem(s, b.options); }));

  CLI::App* render =
      bench->add_subcommand("render", "Frame (render + PNG) and export cost, both GL backends");
  add_case(*render, a->bed, false);
  render->add_option("--frames", a->render.frames, "Timed frames per row")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  render->add_flag("--json", a->render.json, "Print one JSON object");
  out.push_back(on_case(
      render, a, [](const sim::Case& s, BenchArgs& b) { return bench_render(s, b.render); }));

  CLI::App* ui = bench->add_subcommand(
      "ui", "UI fps, view fps and simulated/wall ratio of the offscreen UI on demo cases");
  ui->add_option("cases", a->ui_cases, "Case files")->capture_default_str();
  ui->add_option("--seconds", a->ui_seconds, "Wall seconds of running per case")
      ->capture_default_str()
      ->check(CLI::Range(2.0, 600.0));
  ui->add_option("--set", a->bed.overrides, "Override a key in every case (repeatable)");
  ui->add_flag("--json", a->ui_json, "Print one JSON object");
  out.push_back({ui, [a] { return run_bench_ui(*a); }});
}

}  // namespace app::cli
