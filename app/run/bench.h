// Benchmarks (`fluidbed bench ...`): figures printed, never asserted.
#pragma once

#include "sim/case.h"

namespace app {

struct BenchOptions {
  int steps = 1000;          // steps per measured row
  bool json = false;         // one JSON object on stdout instead of the table
  std::vector<int> threads;  // thread counts to measure; empty = {1, 2}
  int repeat = 1;            // cfd-dem: runs of each row from the same state; the fastest is shown
  std::vector<double> dts;   // cfd-dem: time steps to measure, s; empty = {case dt, 7.5e-5}
  // On 2+ threads, the gas solve beside the next step's pair forces (sim::step_many, as `run`
  // steps); false: after the step, as sim::step does (the same bits, for comparison).
  bool gas_beside = true;
};

int bench_dem(const sim::Case& setup, const BenchOptions& options);

// The coupled model on the settled bed at the case's inlet velocity (default case: 4 m/s), at the
// case dt and at dt = 7.5e-5 s: wall seconds per simulated second, particle-steps per second and
// the split gas solve / void fraction + drag / DEM (and the DEM's neighbour rebuilds / pair
// forces / gather + walls + kicks). With repeat > 1 each row is run that often from the same
// state and the fastest run is reported (a shared machine only ever slows a run down).
int bench_cfd_dem(const sim::Case& setup, const BenchOptions& options);

}  // namespace app
