// The restitution a time step actually gives (docs/model.md section 2): head-on impacts of two of
// the case's particles, gravity off, over the phases of the contact's start within a step. The
// contact law is the case's; the step is the case's dt.
#pragma once

#include "sim/case.h"

namespace sim {

struct RestitutionStats {
  double mean = 0, sd = 0;  // over the phases, -
  double min = 0, max = 0;  // -
  int phases = 0;
};

// `phases` head-on particle-particle impacts at relative speed `speed` (m/s) in the middle of the
// case's column, the gap before contact (2 + (k + 0.5)/phases) speed dt, so the contact starts at
// that fraction of a step. e_out = relative speed after separation / before. Throws
// std::invalid_argument for phases < 1, speed <= 0, or a pair that never separates.
RestitutionStats realised_restitution(const Case& setup, int phases = 16, double speed = 1.0);

}  // namespace sim
