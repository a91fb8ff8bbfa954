#include "sim/fluid/momentum.h"

#include "sim/fluid/staggered.h"

namespace sim {

namespace {

using fluid::Fields;

inline double upwind(double flux, double a, double b) { return flux > 0 ? flux * a : flux * b; }

// Interior y-faces (the walls keep v = 0): u_hat = a (eps u / dt - conv + mv / rho), D = a
// eps'/rho.
void predict_v(GasState& gas, double dt) {
  const GasGrid& g = gas.grid;
  const int ny = g.ny, nz = g.nz;
  const double rho = gas.density, dy = g.dy, dz = g.dz;
  const Fields F{gas};
  std::vector<double>& v_hat = gas.work.v_hat;  // zero on the boundary faces, never written there
  std::vector<double>& dv = gas.work.dv;
  for (int k = 0; k < nz; ++k)
    for (int j = 1; j < ny; ++j) {
      const std::size_t f = static_cast<std::size_t>(g.vface(j, k));
      const double ef0 = 0.5 * (F.E0(j - 1, k) + F.E0(j, k)),
                   ef1 = 0.5 * (F.E1(j - 1, k) + F.E1(j, k));
      // y-fluxes at the cell centres j-1 (west) and j (east) of this face's control volume.
      const double fe = F.E0(j, k) * 0.5 * (F.V(j, k) + F.V(j + 1, k));
      const double fw = F.E0(j - 1, k) * 0.5 * (F.V(j - 1, k) + F.V(j, k));
      // z-fluxes at the corners (j dy, (k+1) dz) and (j dy, k dz).
      double fn, vn_up, vn_dn, fs, vs_up, vs_dn;
      if (k + 1 < nz) {
        const double ec =
            0.25 * (F.E0(j - 1, k) + F.E0(j, k) + F.E0(j - 1, k + 1) + F.E0(j, k + 1));
        fn = ec * 0.5 * (F.W(j - 1, k + 1) + F.W(j, k + 1));
        vn_up = F.V(j, k);
        vn_dn = F.V(j, k + 1);
      } else {  // outlet: zero gradient
        fn = 0.5 * (F.E0(j - 1, k) * F.W(j - 1, k + 1) + F.E0(j, k) * F.W(j, k + 1));
        vn_up = vn_dn = F.V(j, k);
      }
      if (k > 0) {
        const double ec =
            0.25 * (F.E0(j - 1, k - 1) + F.E0(j, k - 1) + F.E0(j - 1, k) + F.E0(j, k));
        fs = ec * 0.5 * (F.W(j - 1, k) + F.W(j, k));
        vs_up = F.V(j, k - 1);
        vs_dn = F.V(j, k);
      } else {  // inlet: gas enters with no y-velocity (the mean of the two faces' fluxes)
        fs = 0.5 *
             (gas.inlet[static_cast<std::size_t>(j - 1)] + gas.inlet[static_cast<std::size_t>(j)]);
        vs_up = 0.0;
        vs_dn = F.V(j, k);
      }
      const double conv =
          (upwind(fe, F.V(j, k), F.V(j + 1, k)) - upwind(fw, F.V(j - 1, k), F.V(j, k))) / dy +
          (upwind(fn, vn_up, vn_dn) - upwind(fs, vs_up, vs_dn)) / dz;
      const double a = 1.0 / (ef1 / dt + gas.kv[f] / rho);
      v_hat[f] = a * (ef0 * gas.v[f] / dt - conv + gas.mv[f] / rho);
      dv[f] = a * ef1 / rho;
    }
}

// Interior z-faces and the outlet face (the inlet face is fixed: w = U/eps').
void predict_w(GasState& gas, double dt) {
  const GasGrid& g = gas.grid;
  const int ny = g.ny, nz = g.nz;
  const double rho = gas.density, dy = g.dy, dz = g.dz;
  const Fields F{gas};
  std::vector<double>& w_hat = gas.work.w_hat;
  std::vector<double>& dw = gas.work.dw;
  for (int k = 1; k <= nz; ++k)
    for (int j = 0; j < ny; ++j) {
      const std::size_t f = static_cast<std::size_t>(g.wface(j, k));
      const bool top = k == nz;
      const double ef0 = top ? F.E0(j, k - 1) : 0.5 * (F.E0(j, k - 1) + F.E0(j, k));
      const double ef1 = top ? F.E1(j, k - 1) : 0.5 * (F.E1(j, k - 1) + F.E1(j, k));
      // z-fluxes at the cell centres k-1 (south) and k (north); the outlet: zero gradient.
      const double fs = F.E0(j, k - 1) * 0.5 * (F.W(j, k - 1) + F.W(j, k));
      const double fn =
          top ? F.E0(j, k - 1) * F.W(j, k) : F.E0(j, k) * 0.5 * (F.W(j, k) + F.W(j, k + 1));
      const double wn_dn = top ? F.W(j, k) : F.W(j, k + 1);
      // y-fluxes at the corners ((j+1) dy, k dz) and (j dy, k dz); zero through the walls.
      const int kn = top ? k - 1 : k;
      double fe = 0, fw = 0;
      if (j + 1 < ny) {
        const double ec =
            0.25 * (F.E0(j, k - 1) + F.E0(j + 1, k - 1) + F.E0(j, kn) + F.E0(j + 1, kn));
        fe = ec * 0.5 * (F.V(j + 1, k - 1) + F.V(j + 1, kn));
      }
      if (j > 0) {
        const double ec =
            0.25 * (F.E0(j - 1, k - 1) + F.E0(j, k - 1) + F.E0(j - 1, kn) + F.E0(j, kn));
        fw = ec * 0.5 * (F.V(j, k - 1) + F.V(j, kn));
      }
      const double we_dn = j + 1 < ny ? F.W(j + 1, k) : F.W(j, k);
      const double ww_up = j > 0 ? F.W(j - 1, k) : F.W(j, k);
      const double conv =
          (upwind(fe, F.W(j, k), we_dn) - upwind(fw, ww_up, F.W(j, k))) / dy +
          (upwind(fn, F.W(j, k), wn_dn) - upwind(fs, F.W(j, k - 1), F.W(j, k))) / dz;
      const double a = 1.0 / (ef1 / dt + gas.kw[f] / rho);
      w_hat[f] = a * (ef0 * gas.w[f] / dt - conv + gas.mw[f] / rho);
      dw[f] = a * ef1 / rho;
    }
}

}  // namespace

void momentum_predictor(GasState& gas, double dt) {
  predict_v(gas, dt);
  predict_w(gas, dt);
}

}  // namespace sim
