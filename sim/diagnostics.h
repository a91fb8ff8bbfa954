// Diagnostics: the scalar numbers of a state, written to diagnostics.csv and shown in plots.
#pragma once

#include "sim/state.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sim {

struct Diagnostics {
  double time = 0;                // s
  std::int64_t step = 0;          // -
  double kinetic_energy = 0;      // translational, J
  double rotational_energy = 0;   // J
  double rms_speed = 0;           // m/s
  double max_speed = 0;           // m/s
  std::size_t contacts = 0;       // open particle-particle contacts, -
  std::size_t wall_contacts = 0;  // open particle-wall contacts, -
  double max_overlap = 0;         // largest overlap / diameter, -
  double bottom_overlap = 0;      // mean overlap / diameter of p-p contacts in the lowest 5 d, -
  double bed_height = 0;          // mean height of the bed surface, m (see bed_profile)
  double solid_fraction = 0;      // bulk solid fraction of the bed, -
  double voidage = 0;             // 1 - solid_fraction, -
  double com_x = 0, com_y = 0, com_z = 0;                 // centre of mass, m
  double momentum_x = 0, momentum_y = 0, momentum_z = 0;  // kg m/s
  std::int64_t list_builds = 0;                           // neighbour-list builds so far, -
  // Gas (zero while the gas is off):
  double inlet_velocity = 0;                      // U, m/s
  double pressure_drop = 0;                       // bed pressure drop, inlet minus outlet, Pa
  double eps_mean = 1, eps_min = 1;               // void fraction over the gas cells, -
  int floor_cells = 0;                            // cells at the void-fraction floor, -
  double mass_residual = 0;                       // max |continuity residual| dt, -
  double gas_momentum_y = 0, gas_momentum_z = 0;  // kg m/s
  double drag_y = 0, drag_z = 0;                  // total drag on the particles, N
};

// Bed height and bulk solid fraction from the slab profile of solid volume along Z (spheres split
// exactly between slabs of half a diameter). Bulk = median slab fraction of the lower part of the
// bed; height = where the profile, scanned from the top, first reaches half the bulk value
// (for a tilted, flat surface that is its mean height). From the spheres' heights z and radii (a
// run's particles, or a particle file's: sim::Snapshot).
struct BedProfile {
  double slab = 0;               // slab thickness, m
  std::vector<double> fraction;  // solid fraction per slab, -
  double bulk_fraction = 0;      // -
  double height = 0;             // m
};
BedProfile bed_profile(const std::vector<double>& z, const std::vector<double>& radius,
                       const Box& box);

Diagnostics compute_diagnostics(const State& state);

// CSV header and row, same column order.
std::string diagnostics_csv_header();
std::string diagnostics_csv_row(const Diagnostics& d);

}  // namespace sim
