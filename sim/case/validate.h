// Rules between case keys and on the derived numbers (single keys are checked as they are read).
// Internal to sim/case*.
#pragma once

#include "sim/case.h"
#include "sim/case/reader.h"

namespace sim::casefile {

// Cells of about `size` along `length`: max(1, round(length / size)) (may exceed an int).
double cell_count(double length, double size);

// Every rule; resolves gas.cell_size > 0 into gas.cells and a lone time.dt > 0 into "custom".
void validate(CaseReader& in, Case& setup);

}  // namespace sim::casefile
