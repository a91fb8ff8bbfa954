// fluidbed run CASE --out DIR [--set ...] [--from FILE] [--force], or run --resume DIR: pour,
// settle and run a case headless (app/run/headless.h).
#include "render/vtk_export.h"

#include "app/cli/command.h"
#include "app/run/headless.h"
#include "app/run/interrupt.h"

#include <cstdio>
#include <filesystem>
#include <memory>

namespace app::cli {

namespace {

struct RunArgs {
  CaseArgs bed;
  CLI::Option* case_option = nullptr;
  RunOptions options;
  std::string resume_dir, from_file;
  CLI::Option* out_option = nullptr;
};

int run_run(RunArgs& a) {
  if (!a.resume_dir.empty()) {
    if (a.case_option->count() > 0 || !a.bed.overrides.empty() || !a.from_file.empty()) {
      std::fprintf(stderr,
                   "error: --resume DIR continues DIR's own case; give no CASE, --set or "
                   "--from with it\n");
      return 1;
    }
    a.options.resume = true;
    a.options.out_dir = a.resume_dir;
    install_interrupt_handlers();
    return run_headless(sim::Case{}, a.options);
  }
  if (a.case_option->count() == 0) {
    std::fprintf(stderr,
                 "error: run needs a CASE (e.g. cases/default/case.toml), or --resume DIR\n");
    return 1;
  }
  if (!a.from_file.empty()) {
    const std::filesystem::path from = std::filesystem::absolute(a.from_file);
    const std::string ext = from.extension().string();
    if (ext == ".vtu" || ext == ".vtp") {
      try {
        a.options.initial =
            std::make_shared<const sim::ParticleTable>(render::read_particles_vtk(from));
        a.options.initial_file = from;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "error: --from: %s\n", e.what());
        return 2;
      }
    } else {
      a.bed.overrides.push_back("particles.from=\"" + from.string() + "\"");
    }
  }
  const std::optional<sim::Case> setup = load(a.bed);
  if (!setup) return 2;
  if (a.out_option->count() == 0)
    std::fprintf(stderr, "writing into %s (the default; --out DIR chooses another folder)\n",
                 std::filesystem::absolute(a.options.out_dir).c_str());
  install_interrupt_handlers();
  return run_headless(*setup, a.options);
}

}  // namespace

void add_run(CLI::App& cli, Commands& out) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* c = cli.add_subcommand("run", "Pour, settle and run a case headless");
  a->case_option =
      c->add_option("case", a->bed.path, "Case: a TOML file, or a folder holding case.toml");
  a->out_option =
      c->add_option("--out", a->options.out_dir, "Output folder")->capture_default_str();
  c->add_option("--set", a->bed.overrides, "Override a key (repeatable)");
  c->add_flag("!--no-progress", a->options.progress, "No progress line");
  c->add_option("--resume", a->resume_dir,
                "Continue the run in this folder from its last checkpoint (no CASE)");
  c->add_flag("--force", a->options.force,
              "Run into a folder that holds a previous run: move that run into "
              "DIR/previous_run_N/ first");
  c->add_option("--from", a->from_file,
                "Start from this bed instead of a pour: a checkpoint (.fbck), a particle CSV, "
                "or a FluidBed .vtu/.vtp");
  out.push_back({c, [a] { return run_run(*a); }});
}

}  // namespace app::cli
