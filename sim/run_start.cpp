#include "sim/run_start.h"

#include "sim/initial_state.h"

namespace sim {

SettleReport start_run(State& state, const Case& setup, const RunStartOptions& options) {
  state = make_state(setup);
  const bool from_file = options.initial || !setup.particles.from.empty();
  if (options.initial) {
    place_particles(state, setup, *options.initial);
  } else if (from_file) {
    place_from_file(state, setup, setup.particles.from);
  } else {
    pour(state, setup);
  }
  SettleReport report;
  if (options.settle && setup.fill.settle) {
    if (options.on_poured) options.on_poured(state);
    report = settle(state, setup, options.on_progress);
  }
  if (!from_file) assign_tracer_groups(state, setup);  // a file's bed keeps its groups
  if (options.on_settled) options.on_settled(state);
  const bool gas = options.gas == GasStart::always ||
                   (options.gas == GasStart::if_coupled && setup.gas.model == GasModel::coupled);
  if (gas) enable_gas(state, setup);
  return report;
}

RunStart start_run(const Case& setup, const RunStartOptions& options) {
  RunStart run;
  run.settle = start_run(run.state, setup, options);
  return run;
}

}  // namespace sim
