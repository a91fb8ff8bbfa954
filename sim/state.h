// State: everything that changes during a run; touched by the simulation thread only.
#pragma once

#include "sim/case.h"
#include "sim/fluid/gas_state.h"
#include "sim/particles/contact_law.h"
#include "sim/particles/dem.h"
#include "sim/particles/neighbor_list.h"
#include "sim/particles/particles.h"

#include <cstdint>
#include <stdexcept>
#include <string>

namespace sim {

// Live knobs: what a user may change while the run goes on (the Case stays read-only).
struct Controls {
  double angle_deg = 0;  // inclination, degrees from vertical
  // U, the superficial gas velocity, m/s: the one value of it in a run. With an inlet schedule
  // the step sets it from the schedule before each gas step.
  double inlet_velocity = 0;
};

// Wall seconds spent per stage since the state was made.
struct StageTimers {
  double neighbors = 0;    // list rebuilds (cell sort, reorder, search)
  double contacts = 0;     // pair forces
  double integration = 0;  // gather + walls + gravity + kicks + drift
};

// A gas step begun at the end of one step and ended in the next (step_many): the particles'
// velocities at its coupling in, in their order of then; if the list was rebuilt in between, the
// radii put back into that order and the force before it is put into the new one. Workspace, not
// state: no step_many call ends with one pending.
struct PendingGas {
  bool on = false;
  std::int64_t builds = 0;  // the neighbour list's builds at the coupling in
  std::vector<double> vx, vy, vz, radius, fx, fy, fz;
};

struct State {
  Particles particles;
  NeighborList neighbors;
  ContactLaw law;
  Box box;
  Controls controls;
  double g0 = kGravity;        // gravity magnitude, m/s^2 (0 switches gravity off, for tests)
  double dt = 0;               // s
  double time = 0;             // simulated time, s
  std::int64_t step = 0;       // DEM steps taken, -
  int threads = 1;             // OpenMP threads, -
  double skin = 0;             // neighbour-list skin, m (numerics.skin * d)
  ContactStats contact_stats;  // of the last force evaluation
  StageTimers timers;
  // The gas (docs/model.md section 3), switched on by enable_gas() after the bed has settled.
  bool gas_on = false;
  GasState gas;
  int gas_every = 1;                       // DEM steps per gas step
  std::vector<InletPoint> inlet_schedule;  // U(t) since gas_time0; empty: controls.inlet_velocity
  std::vector<InletJet> inlet_jets;        // orifices on top of U
  double gas_time0 = 0;                    // simulated time when the gas was switched on, s
  std::int64_t gas_step0 = 0;              // DEM step when the gas was switched on
  PendingGas pending_gas;                  // step_many's
};

// A state that cannot go on: NaN, a particle outside the box, an overlap above half a diameter.
class BlowUpError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Gravity in the column frame, docs/model.md section 1: g0 (0, sin theta, -cos theta).
Vec3 gravity_vector(double angle_deg, double g0 = kGravity);

}  // namespace sim
