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

}  // namespace app
