// The time step and the set-up stages of a run: make the state, pour, settle, step.
#pragma once

#include "sim/case.h"
#include "sim/state.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace sim {

// An empty column with the contact law, box, controls, dt and threads of the case.
State make_state(const Case& setup);

// Random sequential insertion of particles.count non-overlapping spheres into the column, at the
// solid fraction fill.packing_fraction, lowest first, at rest. Seeded by particles.seed.
void pour(State& state, const Case& setup);

// After particles were placed (by pour or by hand: positions, velocities, radius, inv_mass,
// inv_inertia, uniform_inv_mass): build the neighbour list and evaluate the forces, so that step()
// can start.
void start(State& state);

// One step of state.dt (velocity Verlet, docs/model.md section 2), in stages:
//   half kick + drift                    (timers.integration)
//   neighbour list rebuilt if a particle moved half the skin, else it follows the common motion
//                                        (timers.neighbors)
//   pair contact forces                  (timers.contacts)
//   gather: pair + wall contacts, gravity, gas force; second half kick (timers.integration)
//   time advance
//   the gas step, every gas.every steps once enable_gas ran (docs/model.md section 3): void
//   fraction and drag coefficients from the particles, gas momentum + pressure, then the gas force
//   on each particle (drag + pressure gradient), applied by the DEM until the next gas step
//   (its times in gas.stats.coupling_seconds, solve_seconds)
//   checks.
// Throws BlowUpError (state left as it was after the failed step) on NaN, a particle out of the
// box, an overlap above half a diameter, or a gas solution that is not finite or loses mass.
void step(State& state);

// count steps, the same bits as count calls of step(). On two threads or more with the
// depth-averaged gas on, each gas step's solve runs on one thread beside the next step's pair
// forces (it needs none of them), and its force on the particles is added before that step's
// gather; the last step ends its own gas step, so the state between calls is complete. A gas
// solution that blows up is then reported one step later, after that step's pair forces.
void step_many(State& state, std::int64_t count);

// Whether step_many solves the gas beside the pair forces for this state (2+ threads, the
// depth-averaged gas on).
bool gas_solves_beside(const State& state);

struct SettleReport {
  bool settled = false;     // rest criterion met before fill.max_time
  double time = 0;          // simulated time spent settling, s
  std::int64_t steps = 0;   // -
  double wall_seconds = 0;  // s
  double rms_speed = 0;     // at the end, m/s
  double max_speed = 0;     // at the end, m/s
};

// Step until the rms speed < fill.rest_velocity and the largest < fill.max_velocity (checked every
// 0.01 s), or fill.max_time. on_progress(time) is called at every check.
SettleReport settle(State& state, const Case& setup,
                    const std::function<void(const State&)>& on_progress = {});

// Tracer groups after settling, per particles.tracer (lower/upper half along gravity, or
// upper-wall/ lower-wall half across Y).
void assign_tracer_groups(State& state, const Case& setup);

// What each tracer group of the case means, by group: {"lower half at start", "upper half at
// start"} and so on; empty for a bed read from a file (its groups are the file's).
std::vector<std::string> tracer_group_names(const Case& setup);

// Switch the gas on (gas.model = "coupled"): the grid, the inlet, and a first gas step so that the
// particles feel the gas from the next DEM step on.
void enable_gas(State& state, const Case& setup);

// Pour + settle + tracers: the bed every run starts from.
SettleReport prepare_bed(State& state, const Case& setup,
                         const std::function<void(const State&)>& on_progress = {});

}  // namespace sim
