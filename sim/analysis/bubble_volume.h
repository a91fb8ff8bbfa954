// The 3-D size of the bubbles that the tracker finds in a 3-D gas's 2-D view (one slice of cells
// through the depth, or the depth average): the volume of the connected 3-D void that holds each.
// A slice's D_b is the bubble's own only where the slice cuts it through its middle; the volume's
// D_v = (6 V / pi)^(1/3) is the diameter the 3-D rise law u = 0.711 sqrt(g D) is written for.
#pragma once

#include "sim/analysis/bubbles.h"
#include "sim/snapshot.h"

#include <vector>

namespace sim {

// For each bubble, its seeds are the 3-D cells with eps >= bubble_eps in the slice the view shows
// (gas.slice; every i for the depth average) whose centres (y, z) lie within D_b / 2 of its
// centroid: the disc of its area. Its volume is that of the union of the 3-D voids (cells with
// eps >= bubble_eps joined across faces) that hold a seed, m^3, into Bubble::volume; NaN where
// such a void reaches the top row of cells (through the depth it is open to the freeboard: no
// closed bubble in 3-D); 0 where there is no seed. Throws std::invalid_argument on a field whose
// sizes do not match.
void measure_volumes(std::vector<Bubble>& bubbles, const GasField3& gas, double bubble_eps);

// The diameter of the sphere of volume v, m (NaN for NaN, 0 for 0).
double volume_diameter(double v);

}  // namespace sim
