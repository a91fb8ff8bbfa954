// The start of every run: make the state, pour, settle, tracer groups, gas on. The one place the
// sequence is spelled; the CLI run, the UI runner, the experiments, the benchmarks and tools/ab
// all start their beds here.
#pragma once

#include "sim/case.h"
#include "sim/state.h"
#include "sim/step.h"

#include <functional>
#include <memory>

namespace sim {

// Whether the run start ends by switching the gas on (enable_gas).
enum class GasStart {
  off,         // DEM only: the settled bed in still air
  if_coupled,  // when gas.model = "coupled" (default)
  always,      // whatever gas.model says
};

struct ParticleTable;

struct RunStartOptions {
  // A bed read by the caller (e.g. from a ParaView file by render/) in place of the pour and of
  // particles.from; keeps its tracer groups.
  std::shared_ptr<const ParticleTable> initial;
  bool settle = true;  // false: start from the poured cloud (no settle, SettleReport left default)
  GasStart gas = GasStart::if_coupled;
  // Called once after pouring, before settling (only when settling): the bed as poured.
  std::function<void(const State&)> on_poured;
  // Called at every settling check (every 0.01 s): settle()'s on_progress. May throw to cut the
  // start short; the exception leaves start_run.
  std::function<void(const State&)> on_progress;
  // Called once the bed is ready (settled, tracer groups assigned), before the gas goes on.
  std::function<void(const State&)> on_settled;
};

struct RunStart {
  State state;          // the running state: gas on per RunStartOptions::gas
  SettleReport settle;  // how the settling went (default when options.settle is false)
};

// state = make_state(setup); pour, or the bed of particles.from (a checkpoint or a particle CSV,
// with its own tracer groups); settle (unless !options.settle or fill.settle = false);
// assign_tracer_groups (a poured bed); enable_gas (per options.gas). Throws InitialStateError for
// a bad particles.from file. Into `state`, so that a BlowUpError while settling leaves the
// state as it was after the failed step (headless runs report it).
SettleReport start_run(State& state, const Case& setup, const RunStartOptions& options = {});

// The same, returning the state with its report.
RunStart start_run(const Case& setup, const RunStartOptions& options = {});

}  // namespace sim
