// fluidbed: command-line entry. Parses the command line, then checks, runs or benchmarks a case.
#include "sim/case.h"
#include "sim/initial_state.h"
#include "sim/parameters.h"

#include "render/font.h"
#include "render/vtk_export.h"

#include "app/bench.h"
#include "app/cluster/world.h"
#include "app/data_paths.h"
#include "app/experiments.h"
#include "app/headless.h"
#include "app/interrupt.h"
#include "app/palette_file.h"
#include "app/precision/measured_presets.h"
#include "app/precision/stability.h"
#include "app/precision/study.h"
#include "app/rerender.h"
#include "app/ui_app.h"
#include "app/version.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>

namespace {

sim::Case load_or_report(const std::string& path, const std::vector<std::string>& overrides,
                         bool& ok) {
  try {
    ok = true;
    return sim::load_case(app::resolve_case_path(path), overrides);
  } catch (const sim::CaseError& e) {
    std::fprintf(stderr, "%s: %zu problem%s:\n", path.c_str(), e.problems().size(),
                 e.problems().size() == 1 ? "" : "s");
    for (const std::string& p : e.problems()) std::fprintf(stderr, "  %s\n", p.c_str());
    ok = false;
    return {};
  }
}

// The names of an app's subcommands: "check, run, bench, ...".
std::string command_names(const CLI::App& app) {
  std::string names;
  for (const CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; }))
    names += (names.empty() ? "" : ", ") + c->get_name();
  return names;
}

// CLI11 says "A subcommand is required" both for a missing and for a misspelt command. Walks the
// words that must name commands (after fluidbed, bench, experiment) and says which is wrong and
// what the choices are; "" when they are fine (options, from the first "-" on, are CLI11's).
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

}  // namespace

// The command the arguments name, run to its exit code.
int run_command(int argc, char** argv) {
  CLI::App cli{"FluidBed: CFD-DEM simulation of inclined gas-fluidized beds"};
  cli.require_subcommand(1);
  bool mpi = false;  // read by main, before the parse
  cli.add_flag("--mpi", mpi,
               "Join an MPI world even where the launcher is not recognised (mpirun and srun "
               "are): the experiments' angles run as units over its ranks");
  cli.set_version_flag("--version", app::version_line(),
                       "Print the version, git commit and build type");
  cli.footer(
      "Exit codes: 0 done; 1 usage (an unknown command or option, a folder holding a previous "
      "run); 2 a bad case file, --set or initial-state file; 3 the run blew up; 4 a write failed "
      "or the output folder is in use; 130, 143 stopped by SIGINT, SIGTERM (checkpointed).");
  std::vector<std::string> overrides;
  std::string case_path = "cases/default/case.toml";

  CLI::App* check =
      cli.add_subcommand("check", "Validate a case and print it with derived numbers");
  check->add_option("case", case_path, "Case: a TOML file, or a folder holding case.toml")
      ->capture_default_str();
  check->add_option("--set", overrides, "Override a key: --set column.angle_deg=30 (repeatable)");
  bool list_keys = false;
  check->add_flag("--keys", list_keys,
                  "Print every case key (type, default, unit, allowed values) as a Markdown table");

  app::RunOptions run_options;
  CLI::App* run = cli.add_subcommand("run", "Pour, settle and run a case headless");
  run->add_option("case", case_path, "Case: a TOML file, or a folder holding case.toml");
  run->add_option("--out", run_options.out_dir, "Output folder")->capture_default_str();
  run->add_option("--set", overrides, "Override a key (repeatable)");
  run->add_flag("!--no-progress", run_options.progress, "No progress line");
  std::string resume_dir, from_file;
  run->add_option("--resume", resume_dir,
                  "Continue the run in this folder from its last checkpoint (no CASE)");
  run->add_flag("--force", run_options.force,
                "Run into a folder that holds a previous run: move that run into "
                "DIR/previous_run_N/ first");
  run->add_option("--from", from_file,
                  "Start from this bed instead of a pour: a checkpoint (.fbck), a particle CSV, "
                  "or a FluidBed .vtu/.vtp");

  CLI::App* bench = cli.add_subcommand("bench", "Benchmarks");
  bench->require_subcommand(1);
  app::BenchOptions bench_options;
  CLI::App* bench_dem = bench->add_subcommand("dem", "DEM kernel speed on the settled bed");
  bench_dem->add_option("case", case_path, "Case: a TOML file, or a folder holding case.toml")
      ->capture_default_str();
  bench_dem->add_option("--set", overrides, "Override a key (repeatable)");
  bench_dem->add_option("--steps", bench_options.steps, "Steps per row")->capture_default_str();
  bench_dem->add_option("--threads", bench_options.threads, "Thread counts (default 1 2)");
  bench_dem->add_flag("--json", bench_options.json, "Print one JSON object");
  CLI::App* bench_cfd =
      bench->add_subcommand("cfd-dem", "Coupled gas + DEM speed on the default bed");
  bench_cfd->add_option("case", case_path, "Case: a TOML file, or a folder holding case.toml")
      ->capture_default_str();
  bench_cfd->add_option("--set", overrides, "Override a key (repeatable)");
  bench_cfd->add_option("--steps", bench_options.steps, "Steps per row")->capture_default_str();
  bench_cfd->add_option("--threads", bench_options.threads, "Thread counts (default 1 2)");
  bench_cfd->add_flag("--json", bench_options.json, "Print one JSON object");
  bench_cfd
      ->add_option("--repeat", bench_options.repeat,
                   "Runs per row from the same state; the fastest is reported")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  bench_cfd
      ->add_option("--dt", bench_options.dts,
                   "Time steps to measure, s (default: case dt and 7.5e-5)")
      ->check(CLI::PositiveNumber);

  CLI::App* bench_render =
      bench->add_subcommand("render", "Frame (render + PNG) and export cost, both GL backends");
  app::RenderBenchOptions render_bench;
  bench_render->add_option("case", case_path, "Case: a TOML file, or a folder holding case.toml")
      ->capture_default_str();
  bench_render->add_option("--set", overrides, "Override a key (repeatable)");
  bench_render->add_option("--frames", render_bench.frames, "Timed frames per row")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  bench_render->add_flag("--json", render_bench.json, "Print one JSON object");

  // fluidbed render DIR: frames again from a run's ParaView files, other view options.
  app::RerenderOptions rerender;
  std::string colour = "group", view = "lab", backend = "osmesa", resolution = "1280x720";
  bool no_map = false;
  CLI::App* render_cmd = cli.add_subcommand(
      "render", "Render frames and a movie again from a run's vtk/ files (no simulation)");
  render_cmd->add_option("dir", rerender.run_dir, "Output folder of a run (holds vtk/)")
      ->required()
      ->check(CLI::ExistingDirectory);
  render_cmd->add_option("--out", rerender.out_dir,
                         "Where frames/ and movie.mp4 go (default DIR/rerender)");
  render_cmd->add_option("--colour-by", colour, "group | speed | vertical_velocity")
      ->check(CLI::IsMember({"group", "speed", "vertical_velocity"}))
      ->capture_default_str();
  render_cmd->add_option("--view", view, "lab (tilted, gravity down) | column (upright)")
      ->check(CLI::IsMember({"lab", "column"}))
      ->capture_default_str();
  render_cmd->add_option("--backend", backend, "osmesa | egl")
      ->check(CLI::IsMember({"osmesa", "egl"}))
      ->capture_default_str();
  render_cmd->add_option("--resolution", resolution, "WIDTHxHEIGHT in pixels")
      ->capture_default_str();
  render_cmd->add_flag("--no-map", no_map, "No void-fraction map");
  render_cmd->add_option("--bubble-eps", rerender.view.bubble_eps, "Bubble outline level (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.999));
  render_cmd
      ->add_option("--view-height", rerender.view_height,
                   "m of the column drawn above the distributor (0: all; default: the "
                   "run's output.view_height)")
      ->check(CLI::NonNegativeNumber);
  render_cmd->add_flag("--three-d", rerender.view.three_d,
                       "Perspective view instead of the front view");
  render_cmd->add_option("--azimuth", rerender.view.azimuth_deg, "3-D camera azimuth, degrees");
  render_cmd->add_option("--elevation", rerender.view.elevation_deg,
                         "3-D camera elevation, degrees");
  render_cmd->add_option("--fps", rerender.movie_fps, "Movie frames per second")
      ->capture_default_str()
      ->check(CLI::Range(1, 120));
  render_cmd->add_flag("!--no-movie", rerender.movie, "Frames only");
  render_cmd->add_flag("!--no-progress", rerender.progress, "No progress line");

  app::UiOptions ui_options;
  CLI::App* ui = cli.add_subcommand(
      "ui", "Interactive window: tilt the column and turn the gas while it runs (needs a display)");
  ui->add_option("case", case_path, "Case: a TOML file, or a folder holding case.toml")
      ->capture_default_str();
  ui->add_option("--set", overrides, "Override a key (repeatable)");
  ui->add_option(
      "--script", ui_options.script,
      "Scripted actions 'T:action[=value];...' (angle, u, ramp=U0,U1,T, say=TEXT, pause, "
      "resume, step, reset, record, stoprecord, snapshot, screenshot, quit), T in wall s after the "
      "run "
      "starts, @T in simulated s");
  std::string lesson;
  ui->add_option("--lesson", lesson,
                 "A lesson file: timed actions and the texts shown over the view (e.g. "
                 "assets/lessons/fluidization.lesson; see that file for the format)");
  ui->add_option("--width", ui_options.width, "Window width")->capture_default_str();
  ui->add_option("--height", ui_options.height, "Window height")->capture_default_str();
  ui->add_flag("!--no-settle", ui_options.settle, "Start from the poured cloud (no settling)");

  ui->add_flag("--offscreen", ui_options.offscreen,
               "No window: draw the UI into an EGL pbuffer (tests, benchmarks; use --script)");
  ui->add_option("--seconds", ui_options.max_seconds, "Quit after this many seconds of running");

  CLI::App* bench_ui = bench->add_subcommand(
      "ui", "UI fps, view fps and simulated/wall ratio of the offscreen UI on demo cases");
  std::vector<std::string> ui_cases = {"cases/demo/case.toml", "cases/demo_5k/case.toml",
                                       "cases/default/case.toml"};
  double ui_seconds = 10;
  bool ui_json = false;
  bench_ui->add_option("cases", ui_cases, "Case files")->capture_default_str();
  bench_ui->add_option("--seconds", ui_seconds, "Wall seconds of running per case")
      ->capture_default_str()
      ->check(CLI::Range(2.0, 600.0));
  bench_ui->add_option("--set", overrides, "Override a key in every case (repeatable)");
  bench_ui->add_flag("--json", ui_json, "Print one JSON object");

  CLI::App* experiment = cli.add_subcommand("experiment", "The paper's experiments, one by one");
  experiment->require_subcommand(1);
  app::ExperimentOptions experiment_options;
  std::filesystem::path experiment_out = "out/umf";
  std::vector<CLI::Option*> angle_options;  // --angles of each experiment
  // The experiments and `reproduce` share their options: the angles, the output folder, a quick
  // variant for CI and the angles run at once.
  const auto add_run_options = [&](CLI::App* e, std::filesystem::path& out,
                                   const char* quick_help) {
    angle_options.push_back(e->add_option("--angles", experiment_options.angles,
                                          "Angles, degrees (default: the case's experiment.angles)")
                                ->delimiter(',')
                                ->check(CLI::Range(0.0, 90.0)));
    e->add_option("--out", out, "Output folder")->capture_default_str();
    e->add_option("--set", overrides, "Override a key (repeatable)");
    e->add_flag("--quick", experiment_options.quick, quick_help);
    e->add_option("--jobs", experiment_options.jobs,
                  "Angles run at once, threads split between them (default: one per core)")
        ->check(CLI::Range(1, 64));
    e->add_flag("!--no-progress", experiment_options.progress, "No progress line");
  };
  const auto add_experiment = [&](const char* name, const char* what, const char* quick_help) {
    CLI::App* e = experiment->add_subcommand(name, what);
    e->add_option("case", case_path, "Case (a TOML file, or a folder holding case.toml): the bed")
        ->required();
    add_run_options(e, experiment_out, quick_help);
    return e;
  };
  // Options of the runs at the bubbling velocity.
  const auto add_seeds = [&](CLI::App* e, const char* what) {
    e->add_option("--seeds", experiment_options.seeds, what)->check(CLI::Range(1, 100));
  };
  const auto add_umf = [&](CLI::App* e) {
    e->add_option("--umf", experiment_options.umf,
                  "u_mf of the vertical bed for the fluidized fraction, m/s (default: Ergun with "
                  "eps_mf 0.45; reproduce: the measured one)")
        ->check(CLI::Range(0.001, 100.0));
  };
  CLI::App* experiment_umf = add_experiment(
      "umf", "Defluidization sweep per angle: dP against U, u_mf, eps_mf, plateau (paper Fig. 2)",
      "Reduced sweep (8 levels of 0.3 s) for CI");
  CLI::App* experiment_profiles = add_experiment(
      "profiles", "Time-averaged particle velocities against Y at 3 heights (paper Figs. 4, 5)",
      "1.3 s sampled (CI)");
  CLI::App* experiment_bubbles =
      add_experiment("bubbles", "Where the voids rise at 4 m/s, and what they are (paper Fig. 3)",
                     "1.3 s sampled (CI)");
  CLI::App* experiment_fraction = add_experiment(
      "fraction", "Vertical gas velocity across the bed and the fluidized fraction (Figs. 6, 7)",
      "1.3 s sampled (CI)");
  add_umf(experiment_fraction);
  CLI::App* experiment_mixing = add_experiment(
      "mixing", "DM (paper Eq. 15) and Lacey index against time, several pourings (Fig. 9)",
      "1.5 s of gas, 2 pourings (CI)");
  add_seeds(experiment_mixing, "Pourings per angle (default experiment.seeds; --quick 2)");
  for (CLI::App* e : {experiment_bubbles, experiment_profiles, experiment_fraction})
    add_seeds(e, "Pourings per angle, pooled (default 1)");

  // fluidbed reproduce: every experiment on one bed, one report.
  CLI::App* reproduce = cli.add_subcommand("reproduce",
                                           "Every result of the paper (Chaikittisilp et al. 2006) "
                                           "on one bed: DIR/report.md + results.json");
  std::string reproduce_case;
  std::filesystem::path reproduce_out = "out/reproduce";
  reproduce->add_option("case", reproduce_case,
                        "Case file (default cases/default/case.toml; --quick: "
                        "cases/umf_quick/case.toml)");
  add_run_options(reproduce, reproduce_out,
                  "Reduced: the 2,000-particle bed, 8 u_mf levels of 0.3 s, 1.5 s at 4 m/s, 2 "
                  "pourings (CI)");
  add_seeds(reproduce, "Pourings per angle (default experiment.seeds; --quick 2)");
  add_umf(reproduce);

  // fluidbed precision: the speed-against-error study.
  app::PrecisionOptions precision_options;
  std::filesystem::path precision_out = "out/precision";
  CLI::App* precision = cli.add_subcommand(
      "precision",
      "Speed against error: every fidelity knob's ladder, DIR/report.md + results.json + "
      "presets.toml");
  precision
      ->add_option("case", case_path, "Case (a TOML file, or a folder holding case.toml): the bed")
      ->required();
  precision->add_option("--out", precision_out, "Output folder")->capture_default_str();
  precision->add_option("--set", overrides, "Override a key (repeatable)");
  precision->add_flag("--quick", precision_options.quick,
                      "Short ladders and phases, 2 pourings (CI)");
  precision
      ->add_option("--knobs", precision_options.knobs,
                   "Knobs to step (default all): dt, stiffness, tangential, cells, gas_every, "
                   "protocol, drag, skin, presets")
      ->delimiter(',');
  precision
      ->add_option("--jobs", precision_options.jobs, "Units run at once (default: one per core)")
      ->check(CLI::Range(1, 64));
  precision->add_option("--seeds", precision_options.seeds, "Pourings (default 3; --quick 2)")
      ->check(CLI::Range(1, 100));
  precision->add_flag("!--no-progress", precision_options.progress, "No line per finished unit");
  precision->add_flag("--report-only", precision_options.report_only,
                      "Rewrite DIR's report from its results.json (same case, knobs, --quick)");
  precision->add_flag("--plan", precision_options.plan,
                      "Print the units, their simulated time and particle steps, and the "
                      "estimated wall time; run nothing");
  precision
      ->add_option("--rate", precision_options.rate,
                   "Particle steps per second of one unit, for --plan (default 3.9e6: the "
                   "committed studies' median)")
      ->check(CLI::PositiveNumber);
  precision->add_flag("--resume", precision_options.resume,
                      "Reuse the units an interrupted run of the same options finished "
                      "(DIR/units), run the rest");

  // fluidbed stability: the stability map.
  app::StabilityOptions stability_options;
  std::filesystem::path stability_out = "out/stability";
  CLI::App* stability = cli.add_subcommand(
      "stability",
      "The stability map (dt x stiffness x restitution, gas_every x U) against what check says");
  stability
      ->add_option("case", case_path, "Case (a TOML file, or a folder holding case.toml): the bed")
      ->required();
  stability->add_option("--out", stability_out, "Output folder")->capture_default_str();
  stability->add_option("--set", overrides, "Override a key (repeatable)");
  stability->add_flag("--quick", stability_options.quick, "A coarse grid, short runs (CI)");
  stability->add_flag("!--no-progress", stability_options.progress, "No line per point");

  if (const std::string problem = command_problem(cli, argc, argv); !problem.empty()) {
    std::fprintf(stderr, "error: %s\n", problem.c_str());
    return 1;
  }
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help prints and ends with 0; every other parse problem is a usage error: exit 1.
    const int printed = cli.exit(e);
    return printed == 0 ? 0 : 1;
  }

  render::use_font_file(app::text_font());  // the typeface of frames and charts
  try {  // the colours of every picture: assets/palettes/palettes.toml, where installed
    app::use_palette_file();
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "error: %s (fix the file, or remove it for the built-in colours)\n",
                 e.what());
    return 2;
  }
  // Over MPI ranks only the commands made of units: any other would run whole on every rank.
  if (app::cluster::active() &&
      !(experiment_umf->parsed() || experiment_profiles->parsed() || experiment_bubbles->parsed() ||
        experiment_fraction->parsed() || experiment_mixing->parsed() || reproduce->parsed() ||
        precision->parsed())) {
    std::fprintf(
        stderr,
        "error: under mpirun only `experiment ...`, `reproduce` and `precision` run (their "
        "angles and rungs are spread over the ranks); run this command without mpirun\n");
    return 1;
  }
  if (bench_ui->parsed()) {
    std::vector<sim::Case> cases;
    for (const auto& path : ui_cases) {
      bool loaded = false;
      cases.push_back(load_or_report(path, overrides, loaded));
      if (!loaded) return 2;
    }
    try {
      return app::bench_ui(cases, ui_seconds, ui_json);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 1;
    }
  }

  if (render_cmd->parsed()) {
    int w = 0, h = 0;
    char x = 0;
    if (std::sscanf(resolution.c_str(), "%d%c%d", &w, &x, &h) != 3 || x != 'x' || w < 16 ||
        h < 16 || w > 7680 || h > 7680) {
      std::fprintf(stderr,
                   "error: --resolution %s: expected WIDTHxHEIGHT, each 16..7680 (e.g. 640x360)\n",
                   resolution.c_str());
      return 2;
    }
    rerender.view.width = w;
    rerender.view.height = h;
    const std::map<std::string, render::ColourBy> colours = {
        {"group", render::ColourBy::group},
        {"speed", render::ColourBy::speed},
        {"vertical_velocity", render::ColourBy::vertical_velocity}};
    rerender.view.colour_by = colours.at(colour);
    rerender.view.frame = view == "lab" ? render::ViewFrame::lab : render::ViewFrame::column;
    rerender.view.backend = backend == "egl" ? render::Backend::egl : render::Backend::osmesa;
    rerender.view.voidage_map = !no_map;
    try {
      return app::rerender(rerender);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 1;
    }
  }

  if (reproduce->parsed())
    case_path = !reproduce_case.empty()    ? reproduce_case
                : experiment_options.quick ? "cases/umf_quick/case.toml"
                                           : "cases/default/case.toml";
  if (check->parsed() && list_keys) {
    std::cout << sim::parameter_table_markdown();
    return 0;
  }
  if (run->parsed() && !resume_dir.empty()) {
    if (run->get_option("case")->count() > 0 || !overrides.empty() || !from_file.empty()) {
      std::fprintf(stderr,
                   "error: --resume DIR continues DIR's own case; give no CASE, --set or "
                   "--from with it\n");
      return 1;
    }
    run_options.resume = true;
    run_options.out_dir = resume_dir;
    app::install_interrupt_handlers();
    return app::run_headless(sim::Case{}, run_options);
  }
  if (run->parsed() && run->get_option("case")->count() == 0) {
    std::fprintf(stderr,
                 "error: run needs a CASE (e.g. cases/default/case.toml), or --resume DIR\n");
    return 1;
  }
  if (run->parsed() && !from_file.empty()) {
    const std::filesystem::path from = std::filesystem::absolute(from_file);
    const std::string ext = from.extension().string();
    if (ext == ".vtu" || ext == ".vtp") {
      try {
        run_options.initial =
            std::make_shared<const sim::ParticleTable>(render::read_particles_vtk(from));
        run_options.initial_file = from;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "error: --from: %s\n", e.what());
        return 2;
      }
    } else {
      overrides.push_back("particles.from=\"" + from.string() + "\"");
    }
  }
  bool ok = false;
  const sim::Case setup = load_or_report(case_path, overrides, ok);
  if (!ok) return 2;
  case_path =
      setup.source.empty() ? case_path : setup.source;  // as found (a folder: its case.toml)
  for (const std::string& warning : setup.warnings)
    std::fprintf(stderr, "%s: warning: %s\n", case_path.c_str(), warning.c_str());
  const bool angles_given = std::any_of(angle_options.begin(), angle_options.end(),
                                        [](const CLI::Option* o) { return o->count() > 0; });
  if (!angles_given) experiment_options.angles = setup.experiment.angles;
  try {
    if (check->parsed()) {
      std::cout << "# " << case_path << ": OK\n"
                << sim::to_toml(setup) << "\n"
                << sim::describe_derived(setup) << "\n"
                << app::measured_preset_summary(setup) << "\n";
      return 0;
    }
    if (run->parsed()) {
      app::install_interrupt_handlers();
      return app::run_headless(setup, run_options);
    }
    if (bench_dem->parsed()) return app::bench_dem(setup, bench_options);
    if (bench_cfd->parsed()) return app::bench_cfd_dem(setup, bench_options);
    if (bench_render->parsed()) return app::bench_render(setup, render_bench);
    if (ui->parsed()) {
      if (!lesson.empty()) {
        ui_options.lesson = app::find_data(lesson);
        if (ui_options.lesson.empty()) {
          std::fprintf(stderr, "error: --lesson %s: no such file (here or in %s)\n", lesson.c_str(),
                       "the installed data directory");
          return 2;
        }
      }
      return app::run_ui(setup, ui_options);
    }
    if (experiment_umf->parsed())
      return app::experiment_umf(setup, experiment_options, experiment_out);
    if (experiment_profiles->parsed())
      return app::experiment_profiles(setup, experiment_options, experiment_out);
    if (experiment_bubbles->parsed())
      return app::experiment_bubbles(setup, experiment_options, experiment_out);
    if (experiment_fraction->parsed())
      return app::experiment_fraction(setup, experiment_options, experiment_out);
    if (experiment_mixing->parsed())
      return app::experiment_mixing(setup, experiment_options, experiment_out);
    if (reproduce->parsed()) return app::reproduce(setup, experiment_options, reproduce_out);
    if (stability->parsed()) return app::stability_map(setup, stability_options, stability_out);
    if (precision->parsed()) {
      precision_options.command = "fluidbed";
      for (int i = 1; i < argc; ++i) precision_options.command.append(" ").append(argv[i]);
      return app::precision_study(setup, precision_options, precision_out);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}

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
