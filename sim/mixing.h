// Mixing of two tracer groups (model.md section 5): the Lacey index over a grid of sampling cells.
#pragma once

#include "sim/snapshot.h"

namespace sim {

// Lacey index M = (S0^2 - S^2) / (S0^2 - SR^2) of the fraction of group-1 particles in ny x nz
// sampling cells over the column's Y-Z plane (cells with no particle are left out; S^2 is weighted
// by the particles per cell). S0^2 = p(1 - p) (fully segregated), SR^2 = p(1 - p)/n (random, n the
// mean particles per occupied cell). 0 segregated, 1 random; NaN with fewer than two groups.
double lacey_index(const Snapshot& s, int ny, int nz);

}  // namespace sim
