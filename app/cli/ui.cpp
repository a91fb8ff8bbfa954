// fluidbed ui [CASE]: the interactive window (app/ui/window.h): tilt the column and turn the gas
// while it runs; scripted or offscreen for tests and lessons.
#include "app/cli/command.h"
#include "app/run/data_paths.h"
#include "app/ui/window.h"

#include <cstdio>
#include <memory>

namespace app::cli {

namespace {

struct UiArgs {
  CaseArgs bed;
  UiOptions options;
  std::string lesson;
};

int run_ui_command(UiArgs& a) {
  const std::optional<sim::Case> setup = load(a.bed);
  if (!setup) return 2;
  if (!a.lesson.empty()) {
    a.options.lesson = find_data(a.lesson);
    if (a.options.lesson.empty()) {
      std::fprintf(stderr, "error: --lesson %s: no such file (here or in %s)\n", a.lesson.c_str(),
                   "the installed data directory");
      return 2;
    }
  }
  return run_ui(*setup, a.options);
}

}  // namespace

void add_ui(CLI::App& cli, Commands& out) {
  auto a = std::make_shared<UiArgs>();
  CLI::App* c = cli.add_subcommand(
      "ui", "Interactive window: tilt the column and turn the gas while it runs (needs a display)");
  add_case(*c, a->bed, false);
  c->add_option("--script", a->options.script,
                "Scripted actions 'T:action[=value];...' (angle, u, ramp=U0,U1,T, say=TEXT, pause, "
                "resume, step, reset, record, stoprecord, snapshot, slice=X|mean, screenshot, "
                "quit), T in wall s after the run starts, @T in simulated s");
  c->add_option("--lesson", a->lesson,
                "A lesson file: timed actions and the texts shown over the view (e.g. "
                "assets/lessons/fluidization.lesson; see that file for the format)");
  c->add_option("--width", a->options.width, "Window width")->capture_default_str();
  c->add_option("--height", a->options.height, "Window height")->capture_default_str();
  c->add_flag("!--no-settle", a->options.settle, "Start from the poured cloud (no settling)");
  c->add_flag("--offscreen", a->options.offscreen,
              "No window: draw the UI into an EGL pbuffer (tests, benchmarks; use --script)");
  c->add_option("--seconds", a->options.max_seconds, "Quit after this many seconds of running");
  out.push_back({c, [a] { return run_ui_command(*a); }});
}

}  // namespace app::cli
