// The 3-D gas's momentum predictor (momentum.h): the depth-averaged predictor's scheme written once
// for a face normal to any axis a. Per face, the convection of eps u_a through the six faces of its
// control volume: along a at the neighbouring cell centres, along each other axis b at the edges,
// where eps is the mean of the four cells and the flux the mean of the two b-faces; first-order
// upwind on the old field. Walls (X = 0, D; Y = 0, W) take no flux (free slip), the inlet brings
// gas with no tangential velocity, the outlet has zero gradient.
#include "sim/fluid/momentum.h"

#include <array>

namespace sim {

namespace {

using Index = std::array<int, 3>;

inline double upwind(double flux, double a, double b) { return flux > 0 ? flux * a : flux * b; }

struct View {
  const Gas3& g3;
  const Grid3& g = g3.grid;
  double E0(const Index& c) const { return g3.eps_old[at(c)]; }
  double E1(const Index& c) const { return g3.eps[at(c)]; }
  double U(int a, const Index& q) const {
    return g3.vel[a][static_cast<std::size_t>(g.face(a, q[0], q[1], q[2]))];
  }
  double inlet(const Index& c) const {
    return g3.inlet[static_cast<std::size_t>(g.column(c[0], c[1]))];
  }
  std::size_t at(const Index& c) const {
    return static_cast<std::size_t>(g.cell(c[0], c[1], c[2]));
  }
};

inline Index shifted(Index q, int axis, int by) {
  q[axis] += by;
  return q;
}

// Convection of u_a at face q through the two faces of its control volume normal to b != a. lo and
// hc are the cells behind and ahead of the face along a (hc = lo at the outlet face; there b is
// never Z, so the Z branches below have the cell q ahead).
double cross_flux(const View& F, int a, int b, const Index& q, const Index& lo, const Index& hc) {
  const Grid3& g = F.g;
  const int m = q[b];
  const double uq = F.U(a, q);
  double plus = 0, minus = 0;
  if (m + 1 < g.n[b]) {
    const Index lo_p = shifted(lo, b, 1), hc_p = shifted(hc, b, 1);
    const double ec = 0.25 * (F.E0(lo) + F.E0(hc) + F.E0(lo_p) + F.E0(hc_p));
    const double flux = ec * 0.5 * (F.U(b, lo_p) + F.U(b, hc_p));
    plus = upwind(flux, uq, F.U(a, shifted(q, b, 1)));
  } else if (b == 2) {  // the outlet above a tangential face: zero gradient
    const double flux =
        0.5 * (F.E0(lo) * F.U(2, shifted(lo, 2, 1)) + F.E0(q) * F.U(2, shifted(q, 2, 1)));
    plus = upwind(flux, uq, uq);
  }
  if (m > 0) {
    const Index lo_m = shifted(lo, b, -1), hc_m = shifted(hc, b, -1);
    const double ec = 0.25 * (F.E0(lo_m) + F.E0(hc_m) + F.E0(lo) + F.E0(hc));
    const double flux = ec * 0.5 * (F.U(b, lo) + F.U(b, hc));
    minus = upwind(flux, F.U(a, shifted(q, b, -1)), uq);
  } else if (b == 2) {  // the inlet below: gas enters with no tangential velocity
    const double flux = 0.5 * (F.inlet(lo) + F.inlet(q));
    minus = upwind(flux, 0.0, uq);
  }
  return (plus - minus) / g.h[b];
}

// u_hat and D at the faces normal to axis a: the interior ones, and for Z the outlet face too.
void predict(Gas3& g3, int a, double dt, double rho, int threads) {
  const Grid3& g = g3.grid;
  const View F{g3};
  const int m0 = g.n[0] + (a == 0), m1 = g.n[1] + (a == 1), m2 = g.n[2] + (a == 2);
  std::vector<double>& hat = g3.work.hat[a];
  std::vector<double>& dcoef = g3.work.dcoef[a];
  const std::vector<double>& kf = g3.k[a];
  const std::vector<double>& mf = g3.m[a];
  const std::vector<double>& u = g3.vel[a];
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int k = 0; k < m2; ++k)
    for (int j = 0; j < m1; ++j)
      for (int i = 0; i < m0; ++i) {
        const Index q{i, j, k};
        const bool outlet = a == 2 && k == g.n[2];
        if (q[a] == 0 || (q[a] == g.n[a] && !outlet)) continue;  // walls and inlet: fixed
        const Index lo = shifted(q, a, -1);
        const Index hc = outlet ? lo : q;
        const double ef0 = outlet ? F.E0(lo) : 0.5 * (F.E0(lo) + F.E0(q));
        const double ef1 = outlet ? F.E1(lo) : 0.5 * (F.E1(lo) + F.E1(q));
        // Along a, at the cell centres ahead and behind.
        const double uq = F.U(a, q), um = F.U(a, lo);
        double ahead;
        if (outlet) {
          ahead = upwind(F.E0(lo) * uq, uq, uq);
        } else {
          const double up = F.U(a, shifted(q, a, 1));
          ahead = upwind(F.E0(q) * 0.5 * (uq + up), uq, up);
        }
        const double behind = upwind(F.E0(lo) * 0.5 * (um + uq), um, uq);
        double conv = (ahead - behind) / g.h[a];
        for (int b = 0; b < 3; ++b)
          if (b != a) conv += cross_flux(F, a, b, q, lo, hc);
        const std::size_t f = static_cast<std::size_t>(g.face(a, i, j, k));
        const double coef = 1.0 / (ef1 / dt + kf[f] / rho);
        hat[f] = coef * (ef0 * u[f] / dt - conv + mf[f] / rho);
        dcoef[f] = coef * ef1 / rho;
      }
}

}  // namespace

void momentum_predictor_3d(GasState& gas, double dt, int threads) {
  for (int a = 0; a < 3; ++a) predict(gas.g3, a, dt, gas.density, threads);
}

}  // namespace sim
