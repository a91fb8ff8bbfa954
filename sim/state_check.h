// A State read from a file (a checkpoint) checked before anything indexes with it: every array's
// length against the counts it is indexed with, every stored index in range, the neighbour list's
// derived layout (owners, force blocks, bands) equal to what its rows give, the gas fields against
// the gas grid and the grid against the box, and every scalar finite and in its range. A state that
// passes can be stepped without reading or writing outside an array; whether it is physical (no
// overlap above half a diameter, no NaN after a step) the step's own checks say.
#pragma once

#include "sim/state.h"

#include <string>

namespace sim {

// The first problem found, as "what is wrong (what was found)", or "" when there is none.
std::string state_problem(const State& s);

}  // namespace sim
