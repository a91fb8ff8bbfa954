// Gas step, momentum predictor (docs/model.md section 3, gas equations):
//   (eps' u' - eps u)/dt + div(eps u u) = -(eps'/rho) grad P' + (1/rho) sum_p w_p c_p (u_p - u')/V
// per interior face, convection explicit (first-order upwind on the old field) and the drag
// implicit (the sums kv, mv, kw, mw from drag_to_faces), so that the new face velocity is linear
// in the pressure gradient: u' = u_hat - D grad P'.
#pragma once

#include "sim/fluid/gas_state.h"

namespace sim {

// u_hat and D at the interior y-faces (gas.work.v_hat, dv) and at the interior z-faces and the
// outlet face (gas.work.w_hat, dw); the inlet (superficial velocities gas.inlet) enters the
// convection.
void momentum_predictor(GasState& gas, double dt);

// The same for the 3-D gas (gas.g3): u_hat and D at the interior x-, y- and z-faces and the outlet
// faces (gas.g3.work.hat, dcoef), per axis (momentum_3d.cpp).
void momentum_predictor_3d(GasState& gas, double dt, int threads);

}  // namespace sim
