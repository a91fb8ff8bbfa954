// The derived numbers of the contact law (docs/model.md sections 2 and 2.7): masses, dashpots,
// contact times, the time step in use and its stability limits, for the linear law and for
// Hertz-Mindlin. Internal to sim/case*; derive() (sim/case.cpp) calls it first.
#pragma once

#include "sim/case.h"

namespace sim::casefile {

// Fills d's particle, contact and time-step numbers from setup (whose wall_restitution and
// friction "same as" markers derive() has resolved), and d.impact_velocity.
void derive_contact(const Case& setup, Derived& d);

// Hertz-Mindlin: a bed the gas presses on the lid with `force` (N) on each particle of its top
// layer (and so, on the contacts beneath) stiffens as sqrt(delta): where that pressed stiffness
// (d.pressed_stiffness, a p-p contact under the force) exceeds d.k_n, the packed bed's limit
// takes it. Measured on cases/demo at the paper's dt (E = 2.4e6 Pa): pressed at U = 6.3 m/s (a
// lid overlap of 0.10 d) the bed blew up, at 4 m/s it held. No-op for the linear law.
void press_hertz_bed(Derived& d, double diameter, double force);

}  // namespace sim::casefile
