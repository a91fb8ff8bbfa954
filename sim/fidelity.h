// Fidelity presets (case key time.fidelity): the numerical settings a scene needs, one row each.
// A preset chooses the DEM time step (a fixed dt, or a fraction of the particle-particle contact
// time t_c) and the DEM steps per gas step. Their measured cost and error are in
// docs/precision/presets.toml (`fluidbed precision` writes it; `fluidbed check` prints it).
#pragma once

#include <span>
#include <string_view>

namespace sim {

// The presets (paper: the seed's dt = 2e-4 s; demo, movie, resolved: fractions of the contact
// time) and custom (time.dt as given). "seed" is read as paper.
enum class Fidelity { paper, demo, movie, resolved, custom };

struct FidelityPreset {
  Fidelity fidelity = Fidelity::paper;
  std::string_view name;         // the case-file spelling
  double dt = 0;                 // s, a fixed time step (the paper's), or 0
  double steps_per_contact = 0;  // dt = t_c / steps_per_contact when dt is 0
  int gas_every = 1;             // DEM steps per gas step unless time.gas_every is given
  std::string_view purpose;      // one line for `fluidbed check` and the case-file table
  // > 0: dt is also at most this over omega_rot, the rotational mode of a particle held by 6
  // tangential springs (docs/model.md section 7), for beds whose k_t makes it the faster mode.
  double rotational_omega_dt = 0;
};

// The presets in the order of the case-file table (custom last: time.dt and time.gas_every).
std::span<const FidelityPreset> fidelity_presets();

// The row of one fidelity.
const FidelityPreset& fidelity_preset(Fidelity fidelity);

// The time step a preset gives a contact of duration t_c and a rotational mode of angular frequency
// omega_rot (custom: 0, the case's time.dt rules).
double preset_dt(const FidelityPreset& preset, double contact_time, double omega_rot);

}  // namespace sim
