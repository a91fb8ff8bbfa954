// Mixing of two tracer groups (docs/model.md section 5): DM (seed Eq. 15) in sampling boxes and
// the Lacey index over a grid of cells. See sim/analysis.h for the conventions.
#pragma once

#include "sim/snapshot.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sim {

// --- Mixing (docs/model.md section 5, "Degree of mixedness") ---

// A sampling box in the column's Y-Z plane, through the whole depth X. y as fractions of the width
// W (0 = upper wall), z as fractions of a reference bed height (pass the settled bed height, so
// the boxes stay put while the bed expands). A particle belongs to a box when its centre lies in
// [lo, hi) both ways.
struct SamplingBox {
  std::string name;
  double y_lo = 0, y_hi = 0;  // fractions of W
  double z_lo = 0, z_hi = 0;  // fractions of the reference bed height
};

// The seed's Fig. 8 (where A-D sit) is missing from our copy and docs/model.md leaves the layout
// open. This one puts a box in each quadrant of the settled bed, 0.3 W x 0.3 h each, inset 0.1 from
// the walls, the distributor and the surface, and 0.2 apart:
//   A: y 0.1-0.4, z 0.1-0.4 (upper wall, bottom)   B: y 0.6-0.9, z 0.1-0.4 (lower wall, bottom)
//   C: y 0.1-0.4, z 0.6-0.9 (upper wall, top)      D: y 0.6-0.9, z 0.6-0.9 (lower wall, top)
// Either tracer layout of the case file (median split of the naturally vertical height, so
// x_c = 1/2, or left/right halves) then starts with two boxes all group 0 and two all group 1:
// DM = 0 at t = 0 (upright; for the default 0.4 m bed also at 30 deg, where the level interface
// and surface still clear the box corners by >= 5 mm). For the default bed a box holds ~1900
// particles, so a random mixture scores DM ~ 1 - 1/sqrt(1900) = 0.977.
std::vector<SamplingBox> default_sampling_boxes();

struct BoxSample {
  std::string name;
  std::int64_t particles = 0;  // n_i, particles in the box
  std::int64_t group1 = 0;     // of which group 1
  double fraction = 0;         // x_i = group1 / particles (NaN when empty)
};

struct MixingResult {
  double dm = 0;         // seed Eq. 15 over the occupied boxes; NaN if none or x_c is 0 or 1
  double dm_random = 0;  // 1 - sqrt(mean_i 1/n_i): the score of a random mixture (below)
  double x_c = 0;        // group-1 number fraction over all particles, -
  int boxes_used = 0;    // N, occupied boxes
  std::vector<BoxSample> boxes;
};

// Seed Eq. 15 as docs/model.md section 5 writes it (no typo to correct in the formula):
//   DM = 1 - sqrt( (1/N) sum_i (x_i - x_c)^2 / (x_c (1 - x_c)) ),
// x_i the group-1 number fraction in box i, x_c that of all particles (group 1 = tracer, every
// other group value counts as "not group 1"). 0 = fully segregated, 1 = every box at x_c.
// The seed says a random mixture scores 1; docs/model.md corrects that: binomial sampling gives
// E (x_i - x_c)^2 = x_c (1 - x_c) / n_i, so a random mixture sits near dm_random (one sample
// scatters about it: with N = 4 boxes, 1 - DM ~ chi_4/2 / sqrt(n), mean 0.94/sqrt(n)).
MixingResult degree_of_mixing(const Snapshot& s, const std::vector<SamplingBox>& boxes,
                              double bed_height);

struct LaceyResult {
  double index = 0;                // M = (s0^2 - s^2) / (s0^2 - sR^2); NaN with one group
  double variance = 0;             // s^2, particle-weighted over occupied cells, -
  double segregated_variance = 0;  // s0^2 = x_c (1 - x_c)
  double random_variance = 0;      // sR^2 = s0^2 / n
  double particles_per_cell = 0;   // n, mean particles per occupied cell (docs/model.md: report it)
  int occupied_cells = 0;
};

// The Lacey index of docs/model.md section 5, M = (s0^2 - s^2) / (s0^2 - sR^2), of the fraction
// of group-1 particles in ny x nz cells over the column's Y-Z plane (cells with no particle are
// left out; s^2 is weighted by the particles per cell). s0^2 = x_c (1 - x_c) (fully segregated),
// sR^2 = s0^2 / n (random, n the mean particles per occupied cell). 0 segregated, 1 random; NaN
// with fewer than two groups or no particle. Throws std::invalid_argument for ny or nz < 1, a box
// of zero width or height, or groups and positions of unequal size.
LaceyResult lacey_mixing(const Snapshot& s, int ny, int nz);

// lacey_mixing(s, ny, nz).index: the number alone (the UI's live plot, tests).
double lacey_index(const Snapshot& s, int ny, int nz);

}  // namespace sim
