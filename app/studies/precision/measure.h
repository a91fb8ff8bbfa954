// One unit of the speed-against-error study: one rung and one pouring. The settled-bed quantities
// come from a pour settled at the rung's settings; the gas quantities from the pouring's reference
// bed (settled once at the reference settings and shared by every rung), run through three phases:
// the fixed bed at 1 m/s, the bubbling bed at the case's experiment.velocity, the u_mf sweep.
// Every quantity is measured by the code the experiments use (sim/analysis, the u_mf sweep).
#pragma once

#include "sim/analysis/umf.h"
#include "sim/case.h"
#include "sim/initial_state.h"

#include "app/studies/precision/ladders.h"

#include <memory>
#include <string>
#include <vector>

namespace app::precision {

// How long each phase runs (the case's [experiment] section, or the quick settings).
struct PhasePlan {
  double fixed_velocity = 1.0;  // m/s, below u_mf: the packed bed's pressure drop
  double fixed_time = 0.3;      // s, its second half averaged
  double bubbling_velocity = 4.0, warmup = 0.5, duration = 2.5;  // m/s, s, s
  double sample_every = 0.02;                                    // s between the analysed snapshots
  static PhasePlan of(const sim::Case& bed, bool quick);
};

// The quantities of interest of one unit; NaN where the unit did not measure them.
struct Quantities {
  double restitution_mean, restitution_sd;  // head-on p-p at 1 m/s over 16 phases, -
  double settled_height, solid_fraction;    // m, -
  double rotational_ratio;                  // rotational / translational energy at rest, -
  double fixed_dp;                          // Pa, at fixed_velocity
  double dp_mean, dp_std;                   // Pa, bubbling phase after the warm-up
  double expansion;                         // mean bed height / settled height, -
  double frequency;                         // Hz, dominant frequency of dP (1-20 Hz)
  double voidage_ratio;                     // upper- / lower-wall half voidage, -
  double dm, lacey;                         // mixing at the end of the bubbling phase, -
  double umf, umf_se, plateau, plateau_se;  // m/s, m/s, Pa, Pa
  Quantities();
};

struct QuantityDef {
  const char* key;   // results.json key
  const char* name;  // for the report
  const char* unit;
  double Quantities::*field;
  bool absolute;  // error as |difference| (restitution: already a fraction), else relative
};

// The quantities of interest in the report's order.
const std::vector<QuantityDef>& quantities();

struct Cost {
  double settle_wall = 0, settle_sim = 0;  // s: the rung's own settling (DEM rungs)
  double gas_wall = 0, gas_sim = 0;        // s: the gas phases
  double particle_steps = 0;               // in the gas phases
  double wall_per_sim() const { return gas_sim > 0 ? gas_wall / gas_sim : 0; }
};

struct UnitResult {
  Quantities q;
  Cost cost;
  // The sweep's levels as detect_umf fitted them, high to low U (empty: none measured).
  std::vector<sim::PressureLevel> sweep;
  std::string error;  // what stopped the unit (a blow-up: a finding of the study), or ""
  bool settled = true;
};

// Pours at the case's seed and settles at the case's settings: the settled-bed quantities (and the
// restitution of its time step); the bed itself into *bed when given.
void measure_settled(const sim::Case& c, UnitResult& out,
                     std::shared_ptr<sim::ParticleTable>* bed = nullptr);

// The gas phases from `bed` at the rung's settings (rung.sweep_only: the u_mf sweep alone).
void measure_gas(const sim::Case& c, const Rung& rung, const PhasePlan& plan,
                 const std::shared_ptr<const sim::ParticleTable>& bed, UnitResult& out);

}  // namespace app::precision
