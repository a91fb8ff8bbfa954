// Benchmarks (`fluidbed bench ...`): figures printed, never asserted.
#pragma once

#include "sim/case.h"

namespace app {

struct BenchOptions {
  int steps = 1000;          // steps per measured row
  bool json = false;         // one JSON object on stdout instead of the table
  std::vector<int> threads;  // thread counts to measure; empty = {1, 2}
};

int bench_dem(const sim::Case& setup, const BenchOptions& options);

// The coupled model on the settled bed at the case's inlet velocity (default case: 4 m/s), at the
// case dt and at dt = 7.5e-5 s: wall seconds per simulated second, particle-steps per second and
// the split gas solve / void fraction + drag / DEM.
int bench_cfd_dem(const sim::Case& setup, const BenchOptions& options);

}  // namespace app
