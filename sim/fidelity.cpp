// The fidelity presets: one row each (sim/fidelity.h). The choice of each row is measured by
// `fluidbed precision` (docs/precision/report.md); change a row and rerun it.
#include "sim/fidelity.h"

#include <algorithm>
#include <array>

namespace sim {
namespace {

constexpr std::array<FidelityPreset, 5> kPresets = {{
    {Fidelity::paper, "paper", 2.0e-4, 0, 1,
     "the seed paper's dt = 2e-4 s (t_c/3.7 for its particles), a gas step every DEM step"},
    {Fidelity::demo, "demo", 0, 4, 2,
     "live class demo: dt = t_c/4 (just inside the rotational limit), gas every 2nd step"},
    {Fidelity::movie, "movie", 0, 5, 2,
     "bubble and slug movies and statistics: dt = t_c/5 (at most 1/omega_rot), gas every 2nd "
     "step",
     1.0},
    {Fidelity::resolved, "resolved", 0, 20, 1,
     "converged numbers: dt = t_c/20, a gas step every DEM step"},
    {Fidelity::custom, "custom", 0, 0, 1, "time.dt as given, time.gas_every as given (1 if not)"},
}};

}  // namespace

std::span<const FidelityPreset> fidelity_presets() { return kPresets; }

const FidelityPreset& fidelity_preset(Fidelity fidelity) {
  for (const FidelityPreset& p : kPresets)
    if (p.fidelity == fidelity) return p;
  return kPresets.back();
}

double preset_dt(const FidelityPreset& preset, double contact_time, double omega_rot) {
  if (preset.dt > 0) return preset.dt;
  if (!(preset.steps_per_contact > 0)) return 0;
  const double dt = contact_time / preset.steps_per_contact;
  return preset.rotational_omega_dt > 0 && omega_rot > 0
             ? std::min(dt, preset.rotational_omega_dt / omega_rot)
             : dt;
}

}  // namespace sim
