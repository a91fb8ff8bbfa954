// The DEM stages of a time step (velocity Verlet, kick-drift-kick; dashpots see the half-step
// velocity): pair contacts, wall contacts + gravity + gather + kick, kick + drift.
// Kernels take everything they use as arguments: no hidden global state.
#pragma once

#include "sim/particles/contact_law.h"
#include "sim/particles/neighbor_list.h"
#include "sim/particles/particles.h"

#include <cstddef>
#include <functional>

namespace sim {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

struct ContactStats {
  std::size_t pp_contacts = 0;  // open particle-particle contacts, -
  std::size_t pw_contacts = 0;  // open particle-wall contacts, -
  double max_overlap = 0;       // largest overlap / smaller diameter of the pair, -
};

// Pair forces summed into the block bands nl.band (and per pair into nl.fx ... if
// nl.record_pair_forces), tangential histories updated (spring increment v_s dt).
ContactStats compute_pair_forces(const Particles& p, NeighborList& nl, const ContactLaw& law,
                                 double dt, int threads);

// The same bits as compute_pair_forces, with beside() run meanwhile on one of the threads (which
// then takes the blocks left over): work that needs neither the pairs nor their forces, e.g. the
// gas solve. On one thread, beside() runs first.
ContactStats compute_pair_forces_beside(const Particles& p, NeighborList& nl, const ContactLaw& law,
                                        double dt, int threads,
                                        const std::function<void()>& beside);

// Per particle: add up its bands' pair forces in block order, add wall contacts and gravity, store
// f and t, then (if kick) v += dt/2 f/m, w += dt/2 t/I. Adds wall contacts to stats.
void gather_forces_and_kick(Particles& p, const NeighborList& nl, const ContactLaw& law,
                            const Box& box, const Vec3& gravity, double dt, bool kick, int threads,
                            ContactStats& stats);

struct DriftResult {
  double max_displacement2 = 0;  // largest |displacement since the list build - nl.shift|^2, m^2
  bool out_of_box = false;       // a particle left the box (or a coordinate became NaN)
};

// v += dt/2 f/m, w += dt/2 t/I, x += dt v.
DriftResult kick_drift(Particles& p, const NeighborList& nl, const Box& box, double dt,
                       int threads);

}  // namespace sim
