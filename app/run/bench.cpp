#include "app/run/bench.h"

#include "sim/clock.h"
#include "sim/diagnostics.h"
#include "sim/run_start.h"
#include "sim/step.h"

#include "app/run/summary.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

namespace app {

namespace {
using sim::Clock;

struct Row {
  std::string phase;
  int threads = 1;
  std::int64_t steps = 0;
  double wall = 0;
  double rate = 0;  // particle-steps per second
  double rebuilds_per_step = 0;
  double pairs_per_particle = 0;
  double contacts_per_particle = 0;
  sim::StageTimers split;
};

// Steps a copy of the state on `threads` threads (timers reset); wall time and rebuilds per step.
struct Timed {
  double wall = 0;
  double rebuilds_per_step = 0;
};
Timed time_steps(sim::State& state, int threads, int steps, bool beside = true) {
  state.threads = threads;
  state.timers = {};
  const std::int64_t builds0 = state.neighbors.builds;
  const auto t0 = Clock::now();
  if (beside)
    sim::step_many(state, steps);
  else
    for (int k = 0; k < steps; ++k) sim::step(state);
  return {std::chrono::duration<double>(Clock::now() - t0).count(),
          static_cast<double>(state.neighbors.builds - builds0) / steps};
}

Row measure(sim::State state, const std::string& phase, int threads, int steps) {
  const Timed t = time_steps(state, threads, steps);
  Row r;
  r.phase = phase;
  r.threads = threads;
  r.steps = steps;
  r.wall = t.wall;
  const double n = static_cast<double>(state.particles.size());
  r.rate = n * steps / r.wall;
  r.rebuilds_per_step = t.rebuilds_per_step;
  r.pairs_per_particle = static_cast<double>(state.neighbors.pairs()) / n;
  r.contacts_per_particle = static_cast<double>(state.contact_stats.pp_contacts) / n;
  r.split = state.timers;
  return r;
}

nlohmann::json row_json(const Row& r) {
  const double tot = r.split.neighbors + r.split.contacts + r.split.integration;
  return {{"phase", r.phase},
          {"threads", r.threads},
          {"steps", r.steps},
          {"wall_seconds", r.wall},
          {"particle_steps_per_second", r.rate},
          {"rebuilds_per_step", r.rebuilds_per_step},
          {"pairs_per_particle", r.pairs_per_particle},
          {"contacts_per_particle", r.contacts_per_particle},
          {"split_fraction",
           {{"neighbors", r.split.neighbors / tot},
            {"contacts", r.split.contacts / tot},
            {"integration", r.split.integration / tot}}}};
}

void print_row(const Row& r) {
  const double tot = r.split.neighbors + r.split.contacts + r.split.integration;
  std::printf("%-8s %7d %8lld %10.3f %14.3e %10.4f %7.2f %8.2f   %5.1f%% %5.1f%% %5.1f%%\n",
              r.phase.c_str(), r.threads, static_cast<long long>(r.steps), r.wall, r.rate,
              r.rebuilds_per_step, r.pairs_per_particle, r.contacts_per_particle,
              100 * r.split.neighbors / tot, 100 * r.split.contacts / tot,
              100 * r.split.integration / tot);
}

struct CoupledRow {
  double dt = 0;
  int threads = 1;
  int steps = 0;
  double wall = 0, gas_solve = 0, coupling = 0, dem = 0;  // of the fastest run, s
  std::vector<double> walls;                              // every run, s
  bool beside = false;  // the gas solve ran beside the pair forces, inside their time
  double rebuilds_per_step = 0;
  double pairs_per_particle = 0, contacts_per_particle = 0;
  double pressure_iterations = 0;  // conjugate-gradient iterations per gas step (3-D gas)
  sim::StageTimers split;          // DEM stages of the fastest run
};

CoupledRow measure_coupled(const sim::State& bed, double dt, int threads, int steps, int repeat,
                           bool beside) {
  CoupledRow r;
  r.dt = dt;
  r.threads = threads;
  r.steps = steps;
  for (int run = 0; run < repeat; ++run) {
    sim::State state = bed;
    state.dt = dt;
    const double solve0 = state.gas.stats.solve_seconds;
    const double coupling0 = state.gas.stats.coupling_seconds;
    const std::int64_t iterations0 = state.gas.stats.pressure_iteration_sum;
    const std::int64_t gas_steps0 = state.gas.stats.steps;
    const Timed t = time_steps(state, threads, steps, beside);
    r.walls.push_back(t.wall);
    if (run > 0 && t.wall >= r.wall) continue;
    r.wall = t.wall;
    r.gas_solve = state.gas.stats.solve_seconds - solve0;
    r.coupling = state.gas.stats.coupling_seconds - coupling0;
    r.beside = beside && sim::gas_solves_beside(state);
    r.dem = r.wall - (r.beside ? 0.0 : r.gas_solve) - r.coupling;
    r.rebuilds_per_step = t.rebuilds_per_step;
    const double n = static_cast<double>(state.particles.size());
    r.pairs_per_particle = static_cast<double>(state.neighbors.pairs()) / n;
    r.contacts_per_particle = static_cast<double>(state.contact_stats.pp_contacts) / n;
    r.split = state.timers;
    const auto gas_steps = static_cast<double>(state.gas.stats.steps - gas_steps0);
    r.pressure_iterations =
        gas_steps > 0
            ? static_cast<double>(state.gas.stats.pressure_iteration_sum - iterations0) / gas_steps
            : 0;
  }
  return r;
}

}  // namespace

int bench_cfd_dem(const sim::Case& setup, const BenchOptions& options) {
  if (setup.gas.model != sim::GasModel::coupled) {
    std::fprintf(stderr,
                 "bench cfd-dem: the case has gas.model = \"none\"; use --set gas.model=coupled\n");
    return 2;
  }
  const std::vector<int> threads =
      options.threads.empty() ? std::vector<int>{1, 2} : options.threads;
  sim::RunStart start = sim::start_run(setup);  // gas.model is coupled: the gas goes on
  sim::State& bed = start.state;
  const sim::SettleReport& rep = start.settle;
  // Let the sudden start pass (0.05 s) so that the rows measure the running bed.
  for (int k = 0; k < static_cast<int>(0.05 / bed.dt); ++k) sim::step(bed);
  const double n = static_cast<double>(bed.particles.size());
  const std::vector<double> dts =
      options.dts.empty() ? std::vector<double>{setup.derived.dt, 7.5e-5} : options.dts;
  std::vector<CoupledRow> rows;
  for (double dt : dts)
    for (int t : threads)
      rows.push_back(
          measure_coupled(bed, dt, t, options.steps, options.repeat, options.gas_beside));
  nlohmann::json out;
  out["case"] = setup.source;
  out["particles"] = setup.particles.count;
  const bool three_d = bed.gas.three_d;
  if (three_d)
    out["gas_cells"] = {setup.gas.cells_x, setup.gas.cells_y, setup.gas.cells_z};
  else
    out["gas_cells"] = {setup.gas.cells_y, setup.gas.cells_z};
  out["gas_solver"] = !three_d              ? (bed.gas.band_solver ? "band" : "sparse LDLT")
                      : bed.gas.band_solver ? "band (3-D)"
                                            : "conjugate gradients (3-D)";
  out["inlet_velocity"] = bed.controls.inlet_velocity;
  out["settle_wall_seconds"] = rep.wall_seconds;
  out["rows"] = nlohmann::json::array();
  for (const CoupledRow& r : rows) {
    const double sim_time = r.dt * r.steps;
    out["rows"].push_back({{"dt", r.dt},
                           {"threads", r.threads},
                           {"steps", r.steps},
                           {"wall_seconds", r.wall},
                           {"wall_seconds_per_simulated_second", r.wall / sim_time},
                           {"particle_steps_per_second", n * r.steps / r.wall},
                           {"wall_seconds_all_runs", r.walls},
                           {"rebuilds_per_step", r.rebuilds_per_step},
                           {"pairs_per_particle", r.pairs_per_particle},
                           {"contacts_per_particle", r.contacts_per_particle},
                           {"pressure_iterations_per_gas_step", r.pressure_iterations},
                           {"gas_solve_beside_pair_forces", r.beside},
                           {"split_fraction",
                            {{"gas_solve", r.gas_solve / r.wall},
                             {"void_fraction_and_drag", r.coupling / r.wall},
                             {"dem", r.dem / r.wall},
                             {"dem_neighbors", r.split.neighbors / r.wall},
                             {"dem_pair_forces", r.split.contacts / r.wall},
                             {"dem_gather_walls_kicks", r.split.integration / r.wall}}}});
  }
  if (options.json) {
    std::cout << out.dump(2) << std::endl;
    return 0;
  }
  const std::string grid = (three_d ? std::to_string(setup.gas.cells_x) + " x " : std::string()) +
                           std::to_string(setup.gas.cells_y) + " x " +
                           std::to_string(setup.gas.cells_z);
  std::printf(
      "fluidbed bench cfd-dem: %s, %d particles, %s gas cells (%s), U = %.2f m/s, %d steps per "
      "row%s\n",
      setup.source.c_str(), setup.particles.count, grid.c_str(),
      out["gas_solver"].get<std::string>().c_str(), bed.controls.inlet_velocity, options.steps,
      options.repeat > 1 ? (", fastest of " + std::to_string(options.repeat) + " runs").c_str()
                         : "");
  std::printf("%10s %7s %14s %14s   %9s %10s %6s  %-22s %10s %8s%s\n", "dt [s]", "threads",
              "wall s/sim s", "p-steps/s", "gas solve", "void+drag", "DEM",
              "(rebuild/pairs/gather)", "rebuild/st", "cont/p", three_d ? "  CG it/step" : "");
  for (const CoupledRow& r : rows) {
    std::printf(
        "%10.3g %7d %14.1f %14.3e   %8.1f%% %9.1f%% %5.1f%%  (%4.1f%% / %4.1f%% / %4.1f%%) %10.3f "
        "%8.2f",
        r.dt, r.threads, r.wall / (r.dt * r.steps), n * r.steps / r.wall,
        100 * r.gas_solve / r.wall, 100 * r.coupling / r.wall, 100 * r.dem / r.wall,
        100 * r.split.neighbors / r.wall, 100 * r.split.contacts / r.wall,
        100 * r.split.integration / r.wall, r.rebuilds_per_step, r.contacts_per_particle);
    if (three_d) std::printf("  %11.1f", r.pressure_iterations);
    std::printf("%s\n", r.beside ? "  *" : "");
  }
  if (std::any_of(rows.begin(), rows.end(), [](const CoupledRow& r) { return r.beside; }))
    std::printf(
        "* the gas solve ran on one thread beside the pair forces: its time is inside theirs, "
        "not added to the DEM's (--gas-beside false: after each step)\n");
  return 0;
}

int bench_dem(const sim::Case& setup, const BenchOptions& options) {
  const std::vector<int> threads =
      options.threads.empty() ? std::vector<int>{1, 2} : options.threads;
  nlohmann::json out;
  out["case"] = setup.source;
  out["particles"] = setup.particles.count;
  out["dt"] = setup.derived.dt;
  out["steps_per_row"] = options.steps;

  // Pouring: particles raining from the cloud onto the floor (the first 0.1 s of fall onwards).
  sim::State poured = sim::make_state(setup);
  sim::pour(poured, setup);
  {
    const int warm = static_cast<int>(0.1 / poured.dt);
    for (int k = 0; k < warm; ++k) sim::step(poured);
  }
  std::vector<Row> pour_rows;
  for (int t : threads) pour_rows.push_back(measure(poured, "pouring", t, options.steps));

  // Packed: the settled bed.
  sim::RunStartOptions dem_only;
  dem_only.gas = sim::GasStart::off;
  sim::RunStart start = sim::start_run(setup, dem_only);
  sim::State& bed = start.state;
  const sim::SettleReport& rep = start.settle;
  const sim::Diagnostics settled = sim::compute_diagnostics(bed);
  std::vector<Row> rows;
  for (int t : threads) rows.push_back(measure(bed, "packed", t, options.steps));

  if (options.json) {
    out["rows"] = nlohmann::json::array();
    for (const Row& r : rows) out["rows"].push_back(row_json(r));
    out["pouring_rows"] = nlohmann::json::array();
    for (const Row& r : pour_rows) out["pouring_rows"].push_back(row_json(r));
    out["settle"] = settle_json(rep, settled, setup.particles.count);
    std::cout << out.dump(2) << std::endl;
  } else {
    std::printf("fluidbed bench dem: %s, %d particles, dt = %.3g s, %d steps per row\n",
                setup.source.c_str(), setup.particles.count, setup.derived.dt, options.steps);
    std::printf("settle (pour + settle, %d threads): %.3f s simulated in %.2f s wall, bed %.4f m\n",
                bed.threads, rep.time, rep.wall_seconds, settled.bed_height);
    std::printf("%-8s %7s %8s %10s %14s %10s %7s %8s   %6s %6s %6s\n", "phase", "threads", "steps",
                "wall [s]", "p-steps/s", "rebuild/st", "pairs/p", "cont/p", "neigh", "contact",
                "integ");
    for (const Row& r : pour_rows) print_row(r);
    for (const Row& r : rows) print_row(r);
  }
  return 0;
}

}  // namespace app
