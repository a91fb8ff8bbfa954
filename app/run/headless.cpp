// Headless runs: the start (fresh, or resumed from the folder's last checkpoint), the stepping with
// its outputs and checkpoints, and the end (summary.json, final files, the movie), whatever ends
// the run: done, a blow-up, a signal or a failed write.
#include "app/run/headless.h"

#include "sim/analysis/bubbles.h"
#include "sim/checkpoint.h"
#include "sim/clock.h"
#include "sim/diagnostics.h"
#include "sim/initial_state.h"
#include "sim/run_start.h"
#include "sim/snapshot.h"
#include "sim/step.h"

#include "app/run/interrupt.h"
#include "app/run/output_files.h"
#include "app/run/output_worker.h"
#include "app/run/run_checkpoint.h"
#include "app/run/run_directory.h"
#include "app/run/summary.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

namespace app {
namespace {

namespace fs = std::filesystem;
using sim::Clock;

// A signal stopped the run (while settling it cannot be checkpointed: --resume settles again).
struct Interrupted {
  int signal;
};

// A write failed: the path and the cause.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Everything a headless run carries from its start to its end.
struct Run {
  sim::Case setup;
  RunOptions options;
  fs::path dir;
  sim::State state;
  nlohmann::json summary;
  std::ofstream csv;
  std::uint64_t csv_bytes = 0;  // diagnostics.csv up to its last complete row
  OutputPlan plan;
  std::unique_ptr<OutputWorker> output;
  std::shared_ptr<const sim::Snapshot> last_good;
  std::int64_t k = 0;          // run steps done since the gas went on (or the settled bed)
  std::int64_t k_session = 0;  // ... by this process
  double run_wall_before = 0;  // run wall time of the processes before a resume, s
  double run_wall = 0;         // this process, s
  Clock::time_point wall0 = Clock::now();
  bool settled_written = false;
  // The bubbles of the output snapshots (coupled gas, output.bubble_eps > 0).
  std::unique_ptr<sim::BubbleTracker> bubbles;
  std::string bubbles_error;  // why tracking stopped, if it did
  std::string bubbles_text;   // the tracker a resumed run's checkpoint carried
  double bubbles_since = -1;  // s: tracked only since this restart (-1: from the gas on)
  std::vector<sim::BubblePath> bubble_paths;  // drawn on the frames: the last tracked bubbles
};

// The snapshot a frame draws: s, with the tracked bubbles' paths when there are any (a copy).
std::shared_ptr<const sim::Snapshot> with_paths(std::shared_ptr<const sim::Snapshot> s,
                                                const std::vector<sim::BubblePath>& paths) {
  if (paths.empty()) return s;
  auto drawn = std::make_shared<sim::Snapshot>(*s);
  drawn->bubble_paths = paths;
  return drawn;
}

// Appends rows to diagnostics.csv; a failed write truncates it back to its last complete row.
// run_time: the users' clock, s since the gas went on (the run's start), for the run's rows; nan
// while pouring and settling (their `time` counts from the pour).
void csv_row(Run& run, const std::string& phase, const sim::Diagnostics& d) {
  char run_time[32] = "nan";
  if (phase == "run")
    std::snprintf(run_time, sizeof run_time, "%.6f", static_cast<double>(run.k) * run.state.dt);
  const std::string row = phase + ',' + run_time + ',' + sim::diagnostics_csv_row(d) + '\n';
  run.csv << row << std::flush;
  if (!run.csv) {
    const fs::path path = run.dir / "diagnostics.csv";
    std::error_code ignored;
    fs::resize_file(path, run.csv_bytes, ignored);
    throw IoError(path.string() + ": write failed: " + write_error_cause(errno));
  }
  run.csv_bytes += row.size();
}

void write_summary(Run& run) {
  write_file_atomic(run.dir / "summary.json", run.summary.dump(2) + "\n");
}

// The state now, with what a resumed run needs to continue its outputs; the last two are kept.
void write_run_checkpoint(Run& run) {
  if (run.output) run.output->drain();  // every output time taken is on disk
  RunCheckpoint records;
  records.run_step = run.k;
  records.csv_bytes = run.csv_bytes;
  records.run_wall = run.run_wall_before + run.run_wall;
  if (run.output) {
    const OutputStats st = run.output->stats();
    records.frames = run.plan.first_frame + st.frames;
    records.vtk = run.plan.first_vtk + st.vtk_files;
  }
  records.settle = run.summary.value("settle", nlohmann::json::object()).dump();
  records.run_id = run.summary.value("run_id", std::string());
  if (run.bubbles) records.bubbles = run.bubbles->to_text();
  records.bubbles_error = run.bubbles_error;
  try {
    app::write_run_checkpoint(run.dir, run.setup, run.state, records);
  } catch (const sim::CheckpointError& error) {
    throw IoError(error.what());
  }
}

// --- Bubbles ---

// Feeds an output snapshot to the tracker. The analysis refusing a snapshot (a field it cannot
// read) ends the tracking, not the run: the reason goes to summary.json.
void track_bubbles(Run& run, const sim::Snapshot& s) {
  if (!run.bubbles || !run.bubbles_error.empty() || s.gas.empty()) return;
  try {
    run.bubbles->add(s);
    // The paths only frames draw (live_paths reads every record so far).
    if (!run.plan.frames_dir.empty()) run.bubble_paths = sim::live_paths(*run.bubbles);
  } catch (const std::invalid_argument& e) {
    run.bubbles_error = e.what();
    std::fprintf(stderr, "\nwarning: bubble tracking stopped at t = %.4f s: %s\n", s.time,
                 e.what());
  }
}

// A tracker for the run (coupled gas, output.bubble_eps > 0). Resumed, it is the one the
// checkpoint carried, so the run tracks on as if never stopped; from a checkpoint without one
// it tracks from the restart (said in summary.json), the restart snapshot its first.
void start_bubbles(Run& run) {
  if (run.setup.gas.model != sim::GasModel::coupled || !(run.setup.output.bubble_eps > 0)) return;
  if (!run.bubbles_text.empty()) {
    try {
      run.bubbles =
          std::make_unique<sim::BubbleTracker>(sim::BubbleTracker::from_text(run.bubbles_text));
      return;
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "warning: %s; bubbles tracked from the restart\n", e.what());
    }
  }
  sim::BubbleTrackerSettings settings;
  settings.bubble_eps = run.setup.output.bubble_eps;
  run.bubbles = std::make_unique<sim::BubbleTracker>(settings);
  if (run.summary.contains("resumed_from")) run.bubbles_since = run.state.time;
  if (run.last_good) track_bubbles(run, *run.last_good);  // the gas on (or the restart)
}

// bubbles.csv and the "bubbles" object of summary.json. A failed write is reported there and
// does not stop the run's other final files.
void finish_bubbles(Run& run) {
  if (!run.bubbles) return;
  nlohmann::json j = bubbles_json(run.bubbles->summary());
  j["bubble_eps"] = run.setup.output.bubble_eps;
  if (!run.bubbles_error.empty()) j["error"] = run.bubbles_error;
  if (run.bubbles_since >= 0) j["tracked_since"] = run.bubbles_since;  // s, the restart
  try {
    write_bubbles_csv(run.dir / "bubbles.csv", run.bubbles->records());
    j["file"] = "bubbles.csv";
  } catch (const std::exception& e) {
    j["write_error"] = e.what();
    std::fprintf(stderr, "error: %s\n", e.what());
  }
  run.summary["bubbles"] = j;
}

// --- Start ---

void start_outputs(Run& run) {
  run.plan = output_plan(run.setup, run.dir);
  if (!run.plan.frames_dir.empty() || !run.plan.vtk_dir.empty())
    run.output = std::make_unique<OutputWorker>(run.plan);
}

void start_fresh(Run& run) {
  const fs::path csv_path = run.dir / "diagnostics.csv";
  run.csv.open(csv_path, std::ios::trunc);
  if (!run.csv) throw IoError(csv_path.string() + ": cannot write (is the folder writable?)");
  const std::string header = run_csv_header();
  run.csv << header << std::flush;
  run.csv_bytes = header.size();
  start_outputs(run);
  write_summary(run);  // status "running" on disk from the start

  const double n = static_cast<double>(run.setup.particles.count);
  ProgressLine fill_line("settling", run.setup.fill.max_time, run.options.progress, true);
  const auto fill0 = Clock::now();
  std::shared_ptr<const sim::Snapshot> settled;
  sim::RunStartOptions start;
  start.initial = run.options.initial;
  if (!run.options.initial_file.empty())
    run.summary["initial_state"] = run.options.initial_file.string();
  else if (!run.setup.particles.from.empty())
    run.summary["initial_state"] = run.setup.particles.from;
  start.on_progress = [&](const sim::State& s) {
    if (const int signal = interrupt_signal()) throw Interrupted{signal};
    const double wall = sim::seconds_since(fill0);
    fill_line.update(s.time, wall > 0 ? n * static_cast<double>(s.step) / wall : 0.0);
    csv_row(run, "fill", sim::compute_diagnostics(s));
  };
  start.on_settled = [&](const sim::State& s) {
    fill_line.finish();
    settled = sim::take_snapshot(s);
    csv_row(run, "settled", settled->diagnostics);
    write_particles_csv(run.dir / "particles_settled.csv", *settled);
    run.settled_written = true;
  };
  const sim::SettleReport rep = sim::start_run(run.state, run.setup, start);
  run.summary["settle"] = settle_json(rep, settled->diagnostics, n);
  std::fprintf(stderr,
               "settled: %s after %.3f s simulated (%lld steps) in %.1f s wall; bed height "
               "%.4f m, solid fraction %.4f, max overlap %.4f d\n",
               rep.settled ? "at rest" : "NOT at rest (fill.max_time reached)", rep.time,
               static_cast<long long>(rep.steps), rep.wall_seconds, settled->diagnostics.bed_height,
               settled->diagnostics.solid_fraction, settled->diagnostics.max_overlap);
  run.last_good = sim::take_snapshot(run.state);
  csv_row(run, "run", run.last_good->diagnostics);  // the gas on
  if (run.output)
    run.output->push(run.last_good, run.setup.output.frame_every > 0,
                     run.setup.output.vtk_every > 0);
}

// Continues the run in DIR from its newest readable checkpoint; a run stopped before its first
// checkpoint (while settling) starts again from its case (pour and settle are deterministic).
void start_resumed(Run& run) {
  std::ifstream in(run.dir / "summary.json");
  const nlohmann::json previous = nlohmann::json::parse(in, nullptr, false);
  const bool have_summary = in && !previous.is_discarded() && previous.is_object();
  const std::string folder_id =
      have_summary ? previous.value("run_id", std::string()) : std::string();
  if (checkpoints(run.dir).empty()) {
    if (!have_summary || !previous.contains("case_toml") || !previous["case_toml"].is_string())
      throw sim::InitialStateError({run.dir.string() +
                                    ": no checkpoint and no summary.json with the case to "
                                    "resume; start a new run without --resume"});
    run.setup = sim::load_case_string(previous["case_toml"].get<std::string>());
    std::fprintf(stderr, "no checkpoint in %s: the run starts again from its case\n",
                 run.dir.c_str());
    run.summary = case_echo(run.setup);
    run.summary["run_id"] = folder_id.empty() ? new_run_id() : folder_id;
    run.summary["status"] = "running";
    remove_partial_files(run.dir);
    start_fresh(run);
    return;
  }
  std::vector<std::string> refused;
  for (const fs::path& file : checkpoints(run.dir)) {
    try {
      sim::CheckpointExtras extras = sim::read_checkpoint_extras(file);
      const std::string id = extras.texts["run_id"];
      if (!folder_id.empty() && id != folder_id)
        throw sim::CheckpointError(file.string() + ": the checkpoint of another run (run id " +
                                   (id.empty() ? std::string("none") : id) +
                                   "; this folder's run is " + folder_id +
                                   " in summary.json); not resumed");
      run.setup = sim::load_case_string(extras.case_toml);
      run.state = sim::make_state(run.setup);
      sim::read_checkpoint(file, run.state, extras);
      run.k = std::llround(extras.numbers.at("run_step"));
      run.csv_bytes = static_cast<std::uint64_t>(extras.numbers.at("csv_bytes"));
      run.run_wall_before = extras.numbers.at("run_wall");
      run.summary = case_echo(run.setup);
      run.summary["run_id"] = id;
      run.summary["status"] = "running";
      run.summary["settle"] = nlohmann::json::parse(extras.texts.at("settle"));
      run.summary["resumed_from"] = file.filename().string();
      run.bubbles_text = extras.texts["bubbles"];
      run.bubbles_error = extras.texts["bubbles_error"];
      run.plan = output_plan(run.setup, run.dir);
      run.plan.first_frame = static_cast<std::size_t>(extras.numbers["frames"]);
      run.plan.first_vtk = static_cast<std::size_t>(extras.numbers["vtk"]);
      std::fprintf(stderr, "resuming %s at t = %.4f s (step %lld)\n", file.c_str(), run.state.time,
                   static_cast<long long>(run.state.step));
      break;
    } catch (const std::exception& error) {
      refused.push_back(error.what());
      std::fprintf(stderr, "warning: %s\n", error.what());
    }
  }
  if (run.summary.is_null()) {
    std::string why = refused.empty() ? "there is none" : refused.front();
    throw sim::InitialStateError({run.dir.string() + ": no checkpoint to resume (" + why +
                                  "); start a new run without --resume"});
  }
  const fs::path csv_path = run.dir / "diagnostics.csv";
  std::error_code error;
  fs::resize_file(csv_path, run.csv_bytes, error);  // rows after the checkpoint go
  if (error) throw IoError(csv_path.string() + ": cannot continue it (" + error.message() + ")");
  run.csv.open(csv_path, std::ios::app);
  if (!run.csv) throw IoError(csv_path.string() + ": cannot write (is the folder writable?)");
  remove_partial_files(run.dir);
  if (!run.plan.frames_dir.empty() || !run.plan.vtk_dir.empty())
    run.output = std::make_unique<OutputWorker>(run.plan);
  write_summary(run);
  run.last_good = sim::take_snapshot(run.state);
}

// --- Stepping ---

void advance(Run& run) {
  const sim::Case& setup = run.setup;
  const double dt = run.state.dt, n = static_cast<double>(setup.particles.count);
  const std::int64_t out_every = std::max<std::int64_t>(1, output_steps(setup.output.every, dt));
  const std::int64_t total = std::llround(setup.time.end / dt);
  const std::int64_t frame_every = output_steps(setup.output.frame_every, dt);
  const std::int64_t vtk_every = output_steps(setup.output.vtk_every, dt);
  const std::int64_t checkpoint_every = output_steps(setup.output.checkpoint_every, dt);
  ProgressLine line("run", setup.time.end, run.options.progress);
  const auto run0 = Clock::now();
  // Steps up to the next step that writes something, in one call: the gas solve then runs beside
  // the pair forces (sim::step_many).
  auto to_next = [&](std::int64_t k) {
    std::int64_t next = total;
    for (const std::int64_t every : {out_every, frame_every, vtk_every, checkpoint_every})
      if (every > 0) next = std::min(next, (k / every + 1) * every);
    return next - k;
  };
  while (run.k < total) {
    if (const int signal = interrupt_signal()) throw Interrupted{signal};
    const std::int64_t m = to_next(run.k);
    sim::step_many(run.state, m);
    const std::int64_t k = run.k += m;
    run.k_session += m;
    const bool frame = frame_every > 0 && k % frame_every == 0;
    const bool vtk = vtk_every > 0 && k % vtk_every == 0;
    const bool output = run.output && (frame || vtk);
    const bool row = k % out_every == 0 || k == total;
    if ((output || row) && run.last_good->step != run.state.step)
      run.last_good = sim::take_snapshot(run.state);
    if (row) {  // first: a frame of the same step then draws the bubbles just tracked
      csv_row(run, "run", run.last_good->diagnostics);
      track_bubbles(run, *run.last_good);
      if (run.state.gas_on) write_gas_csv(run.dir / "gas_final.csv", run.state.gas);
      run.run_wall = sim::seconds_since(run0);
      line.update(static_cast<double>(k) * dt,
                  run.run_wall > 0 ? n * static_cast<double>(run.k_session) / run.run_wall : 0);
    }
    if (output)
      run.output->push(frame ? with_paths(run.last_good, run.bubble_paths) : run.last_good, frame,
                       vtk);
    run.run_wall = sim::seconds_since(run0);
    if (checkpoint_every > 0 && k % checkpoint_every == 0 && k < total) write_run_checkpoint(run);
  }
  line.finish();
  run.run_wall = sim::seconds_since(run0);
}

// --- End ---

void finish_outputs(Run& run, int& exit_code) {
  if (!run.output) return;
  try {
    run.output->finish();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nerror writing frames / VTK files: %s\n", e.what());
    run.summary["output_error"] = e.what();
    if (exit_code == 0) exit_code = 4;
  }
  const OutputStats st = run.output->stats();
  nlohmann::json out = {{"frames", run.plan.first_frame + st.frames},
                        {"vtk_snapshots", run.plan.first_vtk + st.vtk_files},
                        {"render_seconds", st.render_seconds},
                        {"png_seconds", st.png_seconds},
                        {"vtk_seconds", st.vtk_seconds},
                        {"first_frame_seconds", st.first_frame_seconds},
                        {"simulation_waited_seconds", st.wait_seconds},
                        {"backend", sim::name_of(run.setup.output.backend)}};
  const std::size_t frames = run.plan.first_frame + st.frames;
  if (frames > 0 && run.setup.output.movie && run.summary["status"] == "ok") {
    const fs::path mp4 = run.dir / "movie.mp4";
    const std::string problem = make_movie(run.plan.frames_dir, mp4, run.setup.output.movie_fps);
    if (problem.empty()) {
      out["movie"] = mp4.filename().string();
      std::fprintf(stderr, "movie: %s (%zu frames at %d fps)\n", mp4.c_str(), frames,
                   run.setup.output.movie_fps);
    } else {
      out["movie_problem"] = problem;
      std::fprintf(stderr, "movie: %s\n", problem.c_str());
    }
  }
  run.summary["output"] = out;
  std::fprintf(stderr,
               "output: %zu frames (%.1f ms render + %.1f ms PNG each), %zu VTK snapshots "
               "(%.1f ms each); the simulation waited %.2f s for the writer\n",
               st.frames, st.frames ? 1e3 * st.render_seconds / st.frames : 0.0,
               st.frames ? 1e3 * st.png_seconds / st.frames : 0.0, st.vtk_files,
               st.vtk_files ? 1e3 * st.vtk_seconds / st.vtk_files : 0.0, st.wait_seconds);
}

void finish_summary(Run& run) {
  const sim::State& state = run.state;
  const double n = static_cast<double>(run.setup.particles.count);
  run.summary["steps"] = state.step;
  std::size_t lost = 0;  // outside the column or not finite (0 unless the run blew up)
  const sim::Particles& p = state.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    lost += sim::inside(state.box, p.x[i], p.y[i], p.z[i], p.radius[i]) &&
                    std::isfinite(p.vx[i] + p.vy[i] + p.vz[i])
                ? 0
                : 1;
  run.summary["lost_particles"] = lost;
  const auto final_snap = sim::take_snapshot(state);
  run.summary["finite"] = lost == 0 && std::isfinite(final_snap->diagnostics.kinetic_energy);
  run.summary["run_steps"] = run.k;
  run.summary["simulated_time"] = state.time;
  run.summary["wall_seconds"] = sim::seconds_since(run.wall0);
  const double run_wall = run.run_wall_before + run.run_wall;
  run.summary["run_wall_seconds"] = run_wall;
  run.summary["particle_steps_per_second"] =
      run.run_wall > 0 ? n * static_cast<double>(run.k_session) / run.run_wall : 0.0;
  run.summary["threads"] = state.threads;
  run.summary["time_split_seconds"] = {{"neighbors", state.timers.neighbors},
                                       {"contacts", state.timers.contacts},
                                       {"integration", state.timers.integration}};
  run.summary["final"] = diagnostics_json(final_snap->diagnostics);
  if (state.gas_on)
    run.summary["gas"] = {{"steps", state.gas.stats.steps},
                          {"coupling_seconds", state.gas.stats.coupling_seconds},
                          {"solve_seconds", state.gas.stats.solve_seconds},
                          {"floor_events", state.gas.stats.floor_events},
                          {"cells", {state.gas.grid.ny, state.gas.grid.nz}}};
  if (p.size() > 0) write_particles_csv(run.dir / "particles_final.csv", *final_snap);
  finish_bubbles(run);
  write_summary(run);
}

// The files the run left, for the closing line.
std::string written_files(const fs::path& dir) {
  std::string list;
  for (const char* name :
       {"summary.json", "diagnostics.csv", "particles_settled.csv", "particles_final.csv",
        "particles_last_good.csv", "bubbles.csv", "checkpoint"}) {
    std::error_code error;
    if (fs::exists(dir / name, error)) list += (list.empty() ? "" : ", ") + std::string(name);
  }
  return list;
}

void report_blow_up(Run& run, const sim::BlowUpError& e) {
  std::fprintf(stderr, "\nerror: %s\n", e.what());
  run.summary["status"] = "blow_up";
  run.summary["error"] = e.what();
  if (run.last_good) {
    write_particles_csv(run.dir / "particles_last_good.csv", *run.last_good);
    run.summary["last_good_time"] = run.last_good->time;
    std::fprintf(stderr, "kept the last good state (t = %.4f s) in %s\n", run.last_good->time,
                 (run.dir / "particles_last_good.csv").c_str());
  } else {
    std::fprintf(stderr, "it blew up while settling: no good state after the pour to keep\n");
  }
}

}  // namespace

int run_headless(const sim::Case& setup, const RunOptions& options) {
  const DirectoryMode mode = options.resume  ? DirectoryMode::resume
                             : options.force ? DirectoryMode::force
                                             : DirectoryMode::fresh;
  std::unique_ptr<RunDirectory> folder;
  try {
    folder = std::make_unique<RunDirectory>(options.out_dir, mode);
  } catch (const RunDirectoryError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return e.exit_code();
  }
  if (!folder->moved_to().empty())
    std::fprintf(stderr, "moved the previous run in %s into %s\n", options.out_dir.c_str(),
                 folder->moved_to().c_str());
  Run run;
  run.setup = setup;
  run.options = options;
  run.dir = options.out_dir;
  int exit_code = 0;
  reserve_space(run.dir);
  try {
    if (options.resume) {
      start_resumed(run);
    } else {
      run.summary = case_echo(setup);
      run.summary["run_id"] = new_run_id();
      run.summary["status"] = "running";
      start_fresh(run);
    }
    start_bubbles(run);
    advance(run);
    run.summary["status"] = "ok";
  } catch (const sim::BlowUpError& e) {
    report_blow_up(run, e);
    exit_code = 3;
  } catch (const Interrupted& i) {
    std::fprintf(stderr, "\ninterrupted by signal %d at t = %.4f s\n", i.signal, run.state.time);
    run.summary["status"] = "interrupted";
    exit_code = interrupted_exit_code(i.signal);
  } catch (const sim::InitialStateError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    run.summary["status"] = "bad_input";
    run.summary["error"] = e.what();
    exit_code = 2;
  } catch (const std::exception& e) {  // a failed write: disk full, not writable
    std::fprintf(stderr, "\nerror: %s\n", e.what());
    run.summary["status"] = "io_error";
    run.summary["error"] = e.what();
    run.summary["disk_full"] = std::string(e.what()).find("the disk is full") != std::string::npos;
    exit_code = 4;
  }
  release_space(run.dir);  // room for the final checkpoint and summary.json, even on a full disk
  if (run.summary.is_null()) return exit_code;
  try {
    finish_outputs(run, exit_code);
    const bool stepped = run.state.particles.size() > 0 && run.last_good;
    // The last state, to resume (interrupted) or to look at; a blow-up's state cannot go on.
    if (stepped && exit_code != 3 && run.summary["status"] != "io_error") write_run_checkpoint(run);
    finish_summary(run);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    if (exit_code == 0 || exit_code >= 128) exit_code = 4;
  }
  std::fprintf(stderr, "wrote %s: %s\n", run.dir.c_str(), written_files(run.dir).c_str());
  if (run.summary["status"] == "interrupted")
    std::fprintf(stderr, "continue it with: fluidbed run --resume %s\n", run.dir.c_str());
  return exit_code;
}

}  // namespace app
