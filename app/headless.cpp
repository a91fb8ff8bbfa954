#include "app/headless.h"

#include "sim/diagnostics.h"
#include "sim/run_start.h"
#include "sim/snapshot.h"
#include "sim/step.h"

#include "app/output_files.h"
#include "app/output_worker.h"
#include "app/summary.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace app {

namespace {
using Clock = std::chrono::steady_clock;
}

int run_headless(const sim::Case& setup, const RunOptions& options) {
  namespace fs = std::filesystem;
  fs::create_directories(options.out_dir);
  const fs::path csv_path = options.out_dir / "diagnostics.csv";
  std::ofstream csv(csv_path, std::ios::trunc);
  if (!csv) throw std::runtime_error("cannot write " + csv_path.string());
  csv << "phase," << sim::diagnostics_csv_header() << '\n';

  nlohmann::json summary = case_echo(setup);
  summary["status"] = "running";
  const auto wall0 = Clock::now();
  sim::State state;  // made by start_run; kept when a blow-up ends the run (also while settling)
  const double n = static_cast<double>(setup.particles.count);
  int exit_code = 0;
  std::shared_ptr<const sim::Snapshot> last_good;  // taken at every output time
  std::int64_t run_steps = 0;
  double run_wall = 0;
  // Frames and ParaView files, written by a worker thread in the order the run takes them.
  const OutputPlan plan = output_plan(setup, options.out_dir);
  std::unique_ptr<OutputWorker> output;
  if (!plan.frames_dir.empty() || !plan.vtk_dir.empty()) {
    // A previous run's frames would end up in this run's movie.
    if (!plan.frames_dir.empty()) fs::remove_all(plan.frames_dir);
    if (!plan.vtk_dir.empty()) fs::remove_all(plan.vtk_dir);
    output = std::make_unique<OutputWorker>(plan);
  }
  try {
    // --- Pour and settle ---
    ProgressLine fill_line("settling", setup.fill.max_time, options.progress);
    const auto fill0 = Clock::now();
    // The settled bed is written before the gas goes on (pour and settle happen in still air).
    std::shared_ptr<const sim::Snapshot> settled_snap;
    sim::RunStartOptions start;
    start.on_progress = [&](const sim::State& s) {
      const double wall = std::chrono::duration<double>(Clock::now() - fill0).count();
      fill_line.update(s.time, wall > 0 ? n * static_cast<double>(s.step) / wall : 0.0);
      csv << "fill," << sim::diagnostics_csv_row(sim::compute_diagnostics(s)) << '\n';
    };
    start.on_settled = [&](const sim::State& s) {
      fill_line.finish();
      settled_snap = sim::take_snapshot(s);
      csv << "settled," << sim::diagnostics_csv_row(settled_snap->diagnostics) << '\n'
          << std::flush;
      write_particles_csv(options.out_dir / "particles_settled.csv", *settled_snap);
    };
    const sim::SettleReport rep = sim::start_run(state, setup, start);
    const sim::Diagnostics& settled = settled_snap->diagnostics;
    summary["settle"] = settle_json(rep, settled, n);
    std::fprintf(stderr,
                 "settled: %s after %.3f s simulated (%lld steps) in %.1f s wall; bed height "
                 "%.4f m, solid fraction %.4f, max overlap %.4f d\n",
                 rep.settled ? "at rest" : "NOT at rest (fill.max_time reached)", rep.time,
                 static_cast<long long>(rep.steps), rep.wall_seconds, settled.bed_height,
                 settled.solid_fraction, settled.max_overlap);

    // --- Run (start_run switched the gas on when gas.model = "coupled") ---
    const double t0 = state.time;
    const std::int64_t out_every =
        std::max<std::int64_t>(1, output_steps(setup.output.every, state.dt));
    const std::int64_t total = std::llround(setup.time.end / state.dt);
    const std::int64_t frame_every = output_steps(setup.output.frame_every, state.dt);
    const std::int64_t vtk_every = output_steps(setup.output.vtk_every, state.dt);
    if (output) output->push(sim::take_snapshot(state), frame_every > 0, vtk_every > 0);
    ProgressLine run_line("run", setup.time.end, options.progress);
    const auto run0 = Clock::now();
    csv << "run," << sim::diagnostics_csv_row(sim::compute_diagnostics(state)) << '\n';  // gas on
    for (std::int64_t k = 1; k <= total; ++k) {
      sim::step(state);
      ++run_steps;
      const bool frame = frame_every > 0 && k % frame_every == 0;
      const bool vtk = vtk_every > 0 && k % vtk_every == 0;
      if (output && (frame || vtk)) {
        last_good = sim::take_snapshot(state);
        output->push(last_good, frame, vtk);
      }
      if (k % out_every == 0 || k == total) {
        if (!last_good || last_good->step != state.step) last_good = sim::take_snapshot(state);
        csv << "run," << sim::diagnostics_csv_row(last_good->diagnostics) << '\n' << std::flush;
        if (state.gas_on) write_gas_csv(options.out_dir / "gas_final.csv", state.gas);
        run_wall = std::chrono::duration<double>(Clock::now() - run0).count();
        run_line.update(state.time - t0,
                        run_wall > 0 ? n * static_cast<double>(run_steps) / run_wall : 0);
      }
    }
    run_line.finish();
    run_wall = std::chrono::duration<double>(Clock::now() - run0).count();
    summary["status"] = "ok";
  } catch (const sim::BlowUpError& e) {
    run_wall = std::chrono::duration<double>(Clock::now() - wall0).count();
    std::fprintf(stderr, "\nerror: %s\n", e.what());
    summary["status"] = "blow_up";
    summary["error"] = e.what();
    exit_code = 3;
    if (last_good) {
      write_particles_csv(options.out_dir / "particles_last_good.csv", *last_good);
      summary["last_good_time"] = last_good->time;
      std::fprintf(stderr, "kept the last good state (t = %.4f s) in %s\n", last_good->time,
                   (options.out_dir / "particles_last_good.csv").c_str());
    }
  }
  if (output) {  // drain the queue: every output time taken is written, also after a blow-up
    try {
      output->finish();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "\nerror writing frames / VTK files: %s\n", e.what());
      summary["output_error"] = e.what();
      if (exit_code == 0) exit_code = 4;
    }
    const OutputStats st = output->stats();
    nlohmann::json out = {{"frames", st.frames},
                          {"vtk_snapshots", st.vtk_files},
                          {"render_seconds", st.render_seconds},
                          {"png_seconds", st.png_seconds},
                          {"vtk_seconds", st.vtk_seconds},
                          {"first_frame_seconds", st.first_frame_seconds},
                          {"simulation_waited_seconds", st.wait_seconds},
                          {"backend", sim::name_of(setup.output.backend)}};
    if (st.frames > 0 && setup.output.movie) {
      const fs::path mp4 = options.out_dir / "movie.mp4";
      const std::string problem = make_movie(plan.frames_dir, mp4, setup.output.movie_fps);
      if (problem.empty()) {
        out["movie"] = mp4.filename().string();
        std::fprintf(stderr, "movie: %s (%zu frames at %d fps)\n", mp4.c_str(), st.frames,
                     setup.output.movie_fps);
      } else {
        out["movie_problem"] = problem;
        std::fprintf(stderr, "movie: %s\n", problem.c_str());
      }
    }
    summary["output"] = out;
    std::fprintf(stderr,
                 "output: %zu frames (%.1f ms render + %.1f ms PNG each), %zu VTK snapshots "
                 "(%.1f ms each); the simulation waited %.2f s for the writer\n",
                 st.frames, st.frames ? 1e3 * st.render_seconds / st.frames : 0.0,
                 st.frames ? 1e3 * st.png_seconds / st.frames : 0.0, st.vtk_files,
                 st.vtk_files ? 1e3 * st.vtk_seconds / st.vtk_files : 0.0, st.wait_seconds);
  }
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
  summary["steps"] = state.step;
  {  // particles outside the column or not finite at the end (0 unless the run blew up)
    const sim::Particles& p = state.particles;
    std::size_t lost = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const bool ok = sim::inside(state.box, p.x[i], p.y[i], p.z[i], p.radius[i]) &&
                      std::isfinite(p.vx[i] + p.vy[i] + p.vz[i]);
      lost += ok ? 0 : 1;
    }
    summary["lost_particles"] = lost;
  }
  const auto final_snap = sim::take_snapshot(state);
  summary["finite"] =
      summary["lost_particles"] == 0 && std::isfinite(final_snap->diagnostics.kinetic_energy);
  summary["run_steps"] = run_steps;
  summary["simulated_time"] = state.time;
  summary["wall_seconds"] = wall;
  summary["run_wall_seconds"] = run_wall;
  summary["particle_steps_per_second"] =
      run_wall > 0 ? n * static_cast<double>(run_steps) / run_wall : 0.0;
  summary["threads"] = state.threads;
  summary["time_split_seconds"] = {{"neighbors", state.timers.neighbors},
                                   {"contacts", state.timers.contacts},
                                   {"integration", state.timers.integration}};
  summary["final"] = diagnostics_json(final_snap->diagnostics);
  if (state.gas_on)
    summary["gas"] = {{"steps", state.gas.stats.steps},
                      {"coupling_seconds", state.gas.stats.coupling_seconds},
                      {"solve_seconds", state.gas.stats.solve_seconds},
                      {"floor_events", state.gas.stats.floor_events},
                      {"cells", {state.gas.grid.ny, state.gas.grid.nz}}};
  write_particles_csv(options.out_dir / "particles_final.csv", *final_snap);
  write_file_atomic(options.out_dir / "summary.json", summary.dump(2) + "\n");
  std::fprintf(
      stderr,
      "wrote %s: summary.json, diagnostics.csv, particles_settled.csv, particles_final.csv\n",
      options.out_dir.c_str());
  return exit_code;
}

}  // namespace app
