// What the drag law of a gas needs (sim/coupling/drag_model.h): the model and the particle and gas
// properties it reads. Held by the gas state (sim/fluid/gas_state.h), read by the coupling.
#pragma once

#include "sim/case.h"

namespace sim {

struct DragParameters {
  DragModel model = DragModel::seed;
  double diameter = 0;   // d_p, m
  double density = 0;    // rho_g, kg/m^3
  double viscosity = 0;  // mu, Pa s
};

}  // namespace sim
