// The fidelity knobs of the speed-against-error study (`fluidbed precision`) and the rungs of each
// ladder: what a rung changes on top of the reference settings, which rung of its ladder the
// errors are measured against, and which phases of the measurement it needs.
#pragma once

#include "sim/case.h"

#include "app/studies/experiments.h"

#include <functional>
#include <string>
#include <vector>

namespace app::precision {

// The reference every rung starts from: the case at fidelity "resolved" (dt = t_c/20, a gas step
// every DEM step), the coupled gas on, everything else as the case gives it.
sim::Case reference_case(const sim::Case& bed);

struct Rung {
  std::string knob;         // "dt", "stiffness", ...
  std::string label;        // "t_c/10"
  double value = 0;         // the knob's setting as a number (steps per contact, N/m, cells, ...)
  bool truth = false;       // the ladder's most resolved rung: the others' errors are against it
  bool paper = false;       // the seed paper's own setting on this knob (marked in the figures)
  bool dem = false;         // changes the DEM: settles its own bed (settled-bed quantities)
  bool sweep_only = false;  // changes only the u_mf protocol: only the sweep is run
  std::function<void(sim::Case&)> apply;  // on the reference case
  UmfSweep sweep;                         // the u_mf protocol of this rung
};

// The knobs in the study's order; `fluidbed precision --knobs` takes a subset of these names.
const std::vector<std::string>& knob_names();

// The rungs of one knob for this bed (full or --quick ladder). Throws std::invalid_argument for
// an unknown knob (naming the known ones).
std::vector<Rung> ladder(const std::string& knob, const sim::Case& bed, bool quick);

// The case a rung runs: reference_case(bed) with the rung applied, derived.
sim::Case rung_case(const sim::Case& bed, const Rung& rung);

}  // namespace app::precision
