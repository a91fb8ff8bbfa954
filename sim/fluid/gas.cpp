// Index of this file:
// --- Pressure solver (Eigen) ---
// --- Grid set-up ---
// --- Deposit: void fraction, stencils, drag coefficients ---
// --- Momentum predictor ---
// --- Pressure equation and correction ---
// --- Force on the particles, diagnostics ---
#include "sim/fluid/gas.h"

#include "sim/fluid/band_cholesky.h"
#include "sim/particles/particles.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace sim {

// --- Pressure solver (Eigen) ---

class PressureSolver {
 public:
  BandCholesky band;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  Eigen::SparseMatrix<double> matrix;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd rhs, solution;
  bool analysed = false;
};

PressureSolverHandle::PressureSolverHandle() : impl_(std::make_unique<PressureSolver>()) {}
PressureSolverHandle::~PressureSolverHandle() = default;
PressureSolverHandle::PressureSolverHandle(const PressureSolverHandle&)
    : impl_(std::make_unique<PressureSolver>()) {}
PressureSolverHandle& PressureSolverHandle::operator=(const PressureSolverHandle&) {
  impl_ = std::make_unique<PressureSolver>();
  return *this;
}
PressureSolverHandle::PressureSolverHandle(PressureSolverHandle&&) noexcept = default;
PressureSolverHandle& PressureSolverHandle::operator=(PressureSolverHandle&&) noexcept = default;
PressureSolver& PressureSolverHandle::get() { return *impl_; }

// --- Grid set-up ---

GasState make_gas(const Case& setup) {
  GasState g;
  g.grid.ny = setup.gas.cells_y;
  g.grid.nz = setup.gas.cells_z;
  g.grid.dy = setup.column.width / g.grid.ny;
  g.grid.dz = setup.column.height / g.grid.nz;
  g.grid.depth = setup.column.depth;
  g.drag = {setup.gas.drag, setup.particles.diameter, setup.gas.density, setup.gas.viscosity};
  g.density = setup.gas.density;
  g.band_solver = g.grid.ny <= kBandSolverMaxWidth;
  g.eps_floor = setup.gas.eps_floor;
  const auto nc = static_cast<std::size_t>(g.grid.cells());
  g.solid.assign(nc, 0.0);
  g.eps.assign(nc, 1.0);
  g.eps_old.assign(nc, 1.0);
  g.p.assign(nc, 0.0);
  const auto nv = static_cast<std::size_t>((g.grid.ny + 1) * g.grid.nz);
  const auto nw = static_cast<std::size_t>(g.grid.ny * (g.grid.nz + 1));
  g.v.assign(nv, 0.0);
  g.kv.assign(nv, 0.0);
  g.mv.assign(nv, 0.0);
  g.w.assign(nw, 0.0);
  for (auto* a : {&g.work.v_hat, &g.work.dv, &g.work.gpy}) a->assign(nv, 0.0);
  for (auto* a : {&g.work.w_hat, &g.work.dw, &g.work.gpz}) a->assign(nw, 0.0);
  g.kw.assign(nw, 0.0);
  g.mw.assign(nw, 0.0);
  return g;
}

namespace {

// Fraction of a sphere's volume below the plane at signed distance t from its centre (inv_r =
// 1/r). Branch-free (min/max), so that the per-particle loops vectorise.
inline double sphere_below(double t, double inv_r) {
  const double s = std::min(1.0, std::max(-1.0, t * inv_r));
  return 0.5 + 0.75 * s - 0.25 * s * s * s;
}

// Bilinear stencil on a lattice with nodes at (i + shift) h, i = 0..n-1 (inv_h = 1/h): base node
// and the weight of the upper one. Outside the nodes the value is held constant; a lattice of one
// node gives weight 0. Branch-free.
inline void lattice(double x, double inv_h, double shift, int n, int& base, double& wt) {
  const double s = x * inv_h - shift;
  const int b = std::min(std::max(static_cast<int>(std::floor(s)), 0), std::max(n - 2, 0));
  base = b;
  wt = n < 2 ? 0.0 : std::min(1.0, std::max(0.0, s - b));
}

// Per-face-type lattice offsets of the upper neighbours (0 where the lattice is one node wide).
struct Offsets {
  int oy, oz;
};

inline double interp(const double* a, int base, double wy, double wz, Offsets o) {
  return (1 - wy) * (1 - wz) * a[base] + wy * (1 - wz) * a[base + o.oy] +
         (1 - wy) * wz * a[base + o.oz] + wy * wz * a[base + o.oy + o.oz];
}

inline void spread(double* a, int base, double wy, double wz, Offsets o, double q) {
  a[base] += (1 - wy) * (1 - wz) * q;
  a[base + o.oy] += wy * (1 - wz) * q;
  a[base + o.oz] += (1 - wy) * wz * q;
  a[base + o.oy + o.oz] += wy * wz * q;
}

Offsets cell_offsets(const GasGrid& g) { return {g.ny > 1 ? 1 : 0, g.nz > 1 ? g.ny : 0}; }
Offsets vface_offsets(const GasGrid& g) { return {1, g.nz > 1 ? g.ny + 1 : 0}; }
Offsets wface_offsets(const GasGrid& g) { return {g.ny > 1 ? 1 : 0, g.ny}; }

// The three bilinear stencils of a point: cells, y-faces, z-faces (base index, upper weights).
inline void stencils(const GasGrid& g, double inv_dy, double inv_dz, double y, double z, int& cb,
                     double& cwy, double& cwz, int& vb, double& vwy, double& vwz, int& wb,
                     double& wwy, double& wwz) {
  int jy, kz;
  // Cells: nodes at ((j + 1/2) dy, (k + 1/2) dz).
  lattice(y, inv_dy, 0.5, g.ny, jy, cwy);
  lattice(z, inv_dz, 0.5, g.nz, kz, cwz);
  cb = g.cell(jy, kz);
  // y-faces: nodes at (j dy, (k + 1/2) dz), j = 0..ny.
  lattice(y, inv_dy, 0.0, g.ny + 1, jy, vwy);
  lattice(z, inv_dz, 0.5, g.nz, kz, vwz);
  vb = g.vface(jy, kz);
  // z-faces: nodes at ((j + 1/2) dy, k dz), k = 0..nz.
  lattice(y, inv_dy, 0.5, g.ny, jy, wwy);
  lattice(z, inv_dz, 0.0, g.nz + 1, kz, wwz);
  wb = g.wface(jy, kz);
}

}  // namespace

// --- Deposit: void fraction, stencils, drag coefficients ---

namespace {

// Deposits are summed per block of kBlock particles into the block's own band of grid rows (the
// DEM keeps particles sorted by cell, z slowest, so a block covers a few rows), then each row adds
// the bands that cover it in block order: parallel, and the same bits for any thread count.
constexpr std::size_t kBlock = 1024;

std::size_t blocks_of(std::size_t n) { return (n + kBlock - 1) / kBlock; }

// Rows [k0, k1] (0..nz, covering cells, y-face rows and z-face rows) touched by each block.
void block_bands(const GasGrid& g, const Particles& p, std::vector<int>& k0, std::vector<int>& k1,
                 int threads) {
  const std::size_t n = p.size(), nb = blocks_of(n);
  k0.resize(nb);
  k1.resize(nb);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t b = 0; b < nb; ++b) {
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
      lo = std::min(lo, p.z[i] - p.radius[i]);
      hi = std::max(hi, p.z[i] + p.radius[i]);
    }
    k0[b] = std::clamp(static_cast<int>(std::floor(lo / g.dz)) - 1, 0, g.nz);
    k1[b] = std::clamp(static_cast<int>(std::floor(hi / g.dz)) + 1, 0, g.nz);
  }
}

// Start of each block's band in a buffer with row_len values per row.
std::size_t band_offsets(const std::vector<int>& k0, const std::vector<int>& k1,
                         std::size_t row_len, std::vector<std::size_t>& start) {
  start.resize(k0.size() + 1);
  start[0] = 0;
  for (std::size_t b = 0; b < k0.size(); ++b)
    start[b + 1] = start[b] + static_cast<std::size_t>(k1[b] - k0[b] + 1) * row_len;
  return start.back();
}

// A block's band stacks its quantities: quantity Q (rows of cols values) starts after the earlier
// ones, lead = the summed row length of those (so at lead * band rows into the band).
// out[k][q] = sum over the blocks covering row k, in block order, of that quantity's value.
void reduce_bands(const std::vector<double>& band, const std::vector<std::size_t>& start,
                  const std::vector<int>& k0, const std::vector<int>& k1, std::size_t lead,
                  std::size_t cols, int rows, double* out, int threads) {
  const std::size_t nb = k0.size();
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int k = 0; k < rows; ++k) {
    double* dst = out + static_cast<std::size_t>(k) * cols;
    for (std::size_t q = 0; q < cols; ++q) dst[q] = 0.0;
    for (std::size_t b = 0; b < nb; ++b) {
      if (k < k0[b] || k > k1[b]) continue;
      const auto band_rows = static_cast<std::size_t>(k1[b] - k0[b] + 1);
      const double* src =
          band.data() + start[b] + band_rows * lead + static_cast<std::size_t>(k - k0[b]) * cols;
      for (std::size_t q = 0; q < cols; ++q) dst[q] += src[q];
    }
  }
}

void deposit_particle(const GasGrid& g, double y, double z, double r, double* solid, int off) {
  const double vol = 4.0 / 3.0 * M_PI * r * r * r;
  // Cells the sphere overlaps in each direction (at most 8); the outermost of them take what lies
  // beyond (walls included), so the volume is conserved exactly. The fraction in cell j is
  // F(face j+1) - F(face j), F the sphere's volume fraction below a plane, 0 and 1 at the ends.
  const double inv_dy = 1.0 / g.dy, inv_dz = 1.0 / g.dz;
  const int j0 = std::clamp(static_cast<int>(std::floor((y - r) * inv_dy)), 0, g.ny - 1);
  const int j1 =
      std::min(std::clamp(static_cast<int>(std::floor((y + r) * inv_dy)), 0, g.ny - 1), j0 + 7);
  const int k0 = std::clamp(static_cast<int>(std::floor((z - r) * inv_dz)), 0, g.nz - 1);
  const int k1 =
      std::min(std::clamp(static_cast<int>(std::floor((z + r) * inv_dz)), 0, g.nz - 1), k0 + 7);
  const double inv_r = 1.0 / r;
  double fy[8], fz[8];
  double below = 0;
  for (int j = j0; j < j1; ++j) {
    const double f = sphere_below((j + 1) * g.dy - y, inv_r);
    fy[j - j0] = f - below;
    below = f;
  }
  fy[j1 - j0] = 1.0 - below;
  below = 0;
  for (int k = k0; k < k1; ++k) {
    const double f = sphere_below((k + 1) * g.dz - z, inv_r);
    fz[k - k0] = f - below;
    below = f;
  }
  fz[k1 - k0] = 1.0 - below;
  for (int k = k0; k <= k1; ++k) {
    double* row = solid + (g.cell(0, k) - off);
    const double vz = vol * fz[k - k0];
    for (int j = j0; j <= j1; ++j) row[j] += vz * fy[j - j0];
  }
}

// deposit_particle for spheres no wider than a cell (2 r <= dy, dz), n of them from index i0: each
// overlaps at most two cells each way, so a fixed 2 x 2 stencil gives the same sums (the second
// cell gets exactly 0 when the sphere does not reach it, 1 - 1 in F). The stencils are worked out
// in a vector loop, then added in particle order.
void deposit_small(const GasGrid& g, const double* __restrict py, const double* __restrict pz,
                   const double* __restrict pr, std::size_t i0, std::size_t n, double* solid,
                   int off) {
  const double inv_dy = 1.0 / g.dy, inv_dz = 1.0 / g.dz, dy = g.dy, dz = g.dz;
  const int ny = g.ny, nz = g.nz;
  int c00[kBlock], cj[kBlock], ck[kBlock];  // cell of the lower corner (band index), steps
  double w00[kBlock], w01[kBlock], w10[kBlock], w11[kBlock];
#pragma omp simd
  for (std::size_t q = 0; q < n; ++q) {
    const std::size_t i = i0 + q;
    const double y = py[i], z = pz[i], r = pr[i], inv_r = 1.0 / r;
    const double vol = 4.0 / 3.0 * M_PI * r * r * r;
    const int j0 = std::min(std::max(static_cast<int>(std::floor((y - r) * inv_dy)), 0), ny - 1);
    const int k0 = std::min(std::max(static_cast<int>(std::floor((z - r) * inv_dz)), 0), nz - 1);
    const bool j_in = j0 + 1 < ny, k_in = k0 + 1 < nz;  // else the last cell takes it all
    const double fy0 = j_in ? sphere_below((j0 + 1) * dy - y, inv_r) : 1.0;
    const double fz0 = k_in ? sphere_below((k0 + 1) * dz - z, inv_r) : 1.0;
    const double v0 = vol * fz0, v1 = vol * (1.0 - fz0);
    c00[q] = k0 * ny + j0 - off;
    cj[q] = j_in ? 1 : 0;
    ck[q] = k_in ? ny : 0;
    w00[q] = v0 * fy0;
    w01[q] = v0 * (1.0 - fy0);
    w10[q] = v1 * fy0;
    w11[q] = v1 * (1.0 - fy0);
  }
  for (std::size_t q = 0; q < n; ++q) {
    double* c = solid + c00[q];
    c[0] += w00[q];
    c[cj[q]] += w01[q];
    c[ck[q]] += w10[q];
    c[ck[q] + cj[q]] += w11[q];
  }
}

void deposit_all(GasState& gas, const Particles& p, int threads) {
  const GasGrid& g = gas.grid;
  const std::size_t n = p.size(), nb = blocks_of(n);
  const auto row = static_cast<std::size_t>(g.ny);
  block_bands(g, p, gas.band_k0, gas.band_k1, threads);
  const std::size_t total = band_offsets(gas.band_k0, gas.band_k1, row, gas.band_start);
  std::vector<double>& blk = gas.block_scratch;
  blk.assign(total, 0.0);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t b = 0; b < nb; ++b) {
    double* solid = blk.data() + gas.band_start[b];
    const int off = gas.band_k0[b] * g.ny;
    const std::size_t i0 = b * kBlock, i1 = std::min(n, (b + 1) * kBlock);
    double rmax = 0;
    for (std::size_t i = i0; i < i1; ++i) rmax = std::max(rmax, p.radius[i]);
    if (2.0 * rmax <= std::min(g.dy, g.dz)) {
      deposit_small(g, p.y.data(), p.z.data(), p.radius.data(), i0, i1 - i0, solid, off);
    } else {
      for (std::size_t i = i0; i < i1; ++i)
        deposit_particle(g, p.y[i], p.z[i], p.radius[i], solid, off);
    }
  }
  reduce_bands(blk, gas.band_start, gas.band_k0, gas.band_k1, 0, row, g.nz, gas.solid.data(),
               threads);
}

void update_eps(GasState& gas);

}  // namespace

void deposit_solid_volume(GasState& gas, const Particles& p) {
  deposit_all(gas, p, 1);
  update_eps(gas);
}

namespace {
void update_eps(GasState& gas) {
  const GasGrid& g = gas.grid;
  const double vc = g.cell_volume();
  gas.stats.floor_cells = 0;
  double sum = 0, mn = 1;
  for (std::size_t c = 0; c < gas.solid.size(); ++c) {
    double e = 1.0 - gas.solid[c] / vc;
    if (e < gas.eps_floor) {
      e = gas.eps_floor;
      ++gas.stats.floor_cells;
    }
    gas.eps[c] = e;
    sum += e;
    mn = std::min(mn, e);
  }
  gas.stats.floor_events += gas.stats.floor_cells;
  gas.stats.eps_mean = sum / static_cast<double>(gas.solid.size());
  gas.stats.eps_min = mn;
}
}  // namespace

void gas_step(GasState& gas, Particles& p, double dt, double inlet_velocity, int threads) {
  const GasGrid& g = gas.grid;
  const int ny = g.ny, nz = g.nz;
  const std::size_t n = p.size();
  const double rho = gas.density, vc = g.cell_volume(), dy = g.dy, dz = g.dz;
  const Offsets oc = cell_offsets(g), ov = vface_offsets(g), ow = wface_offsets(g);
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();

  // 1. Void fraction at the new particle positions.
  if (gas.started) gas.eps_old = gas.eps;
  deposit_all(gas, p, threads);
  update_eps(gas);
  if (!gas.started) {
    gas.eps_old = gas.eps;
    // Start from the inlet flow everywhere: w = U / eps at the faces.
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j < ny; ++j) {
        const int kc = std::min(k, nz - 1);
        gas.w[static_cast<std::size_t>(g.wface(j, k))] =
            inlet_velocity / gas.eps[static_cast<std::size_t>(g.cell(j, kc))];
      }
    gas.started = true;
  }

  // 2. Stencils and drag coefficients c_p = V_p beta_p / (1 - eps_p), with the slip to the old
  //    gas velocity; then c_p and c_p u_p spread to the faces with the interpolation weights.
  ParticleStencil& st = gas.stencil;
  for (auto* a : {&st.v_base, &st.w_base}) a->resize(n);
  for (auto* a : {&st.v_wy, &st.v_wz, &st.w_wy, &st.w_wz}) a->resize(n);
  std::vector<double>& cp = p.scratch;  // c_p per particle
  cp.resize(n);
  gas.work.eps_p.resize(n);
  gas.work.slip_p.resize(n);
  {
    // Stencils, void fraction and slip at each particle (a vector loop), then c_p (drag_beta
    // branches between Ergun and Wen-Yu and calls pow in dilute cells).
    int* __restrict vbase = st.v_base.data();
    int* __restrict wbase = st.w_base.data();
    double* __restrict v_wy = st.v_wy.data();
    double* __restrict v_wz = st.v_wz.data();
    double* __restrict w_wy = st.w_wy.data();
    double* __restrict w_wz = st.w_wz.data();
    double* __restrict eps_p = gas.work.eps_p.data();
    double* __restrict slip_p = gas.work.slip_p.data();
    const double* __restrict py = p.y.data();
    const double* __restrict pz = p.z.data();
    const double* __restrict pvx = p.vx.data();
    const double* __restrict pvy = p.vy.data();
    const double* __restrict pvz = p.vz.data();
    const double* __restrict ge = gas.eps.data();
    const double* __restrict gv = gas.v.data();
    const double* __restrict gw = gas.w.data();
    const double inv_dy = 1.0 / dy, inv_dz = 1.0 / dz;
#pragma omp parallel for simd schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
      int cb, vb, wb;
      double cwy, cwz, vwy, vwz, wwy, wwz;
      stencils(g, inv_dy, inv_dz, py[i], pz[i], cb, cwy, cwz, vb, vwy, vwz, wb, wwy, wwz);
      vbase[i] = vb;
      v_wy[i] = vwy;
      v_wz[i] = vwz;
      wbase[i] = wb;
      w_wy[i] = wwy;
      w_wz[i] = wwz;
      const double eps = interp(ge, cb, cwy, cwz, oc);
      const double gy = interp(gv, vb, vwy, vwz, ov);
      const double gz = interp(gw, wb, wwy, wwz, ow);
      const double sx = pvx[i], sy = gy - pvy[i], sz = gz - pvz[i];
      eps_p[i] = eps;
      slip_p[i] = std::sqrt(sx * sx + sy * sy + sz * sz);
    }
    const DragParameters drag = gas.drag;
    const double* __restrict pr = p.radius.data();
    double* __restrict c = cp.data();
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
      const double r = pr[i], eps = eps_p[i];
      const double vol = 4.0 / 3.0 * M_PI * r * r * r;
      c[i] = vol * drag_beta(drag, eps, slip_p[i]) / std::max(1.0 - eps, 1e-6);
    }
  }
  {  // c_p and c_p u_p to the faces, per block band, then summed in block order
    const std::size_t nb = blocks_of(n);
    const auto nv = static_cast<std::size_t>(ny + 1), nw = static_cast<std::size_t>(ny);
    const std::size_t row = 2 * nv + 2 * nw;  // a band stacks kv, mv (nv per row), kw, mw (nw)
    const std::size_t total = band_offsets(gas.band_k0, gas.band_k1, row, gas.band_start);
    std::vector<double>& blk = gas.block_scratch;
    blk.assign(total, 0.0);
    const double inv_vc = 1.0 / vc;
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t b = 0; b < nb; ++b) {
      const int k0 = gas.band_k0[b];
      const auto rows = static_cast<std::size_t>(gas.band_k1[b] - k0 + 1);
      double* kv = blk.data() + gas.band_start[b];
      double* mv = kv + rows * nv;
      double* kw = mv + rows * nv;
      double* mw = kw + rows * nw;
      const int ov_off = k0 * (ny + 1), ow_off = k0 * ny;  // global face index -> band index
      const int* __restrict vbase = st.v_base.data();
      const int* __restrict wbase = st.w_base.data();
      const double* __restrict v_wy = st.v_wy.data();
      const double* __restrict v_wz = st.v_wz.data();
      const double* __restrict w_wy = st.w_wy.data();
      const double* __restrict w_wz = st.w_wz.data();
      const double* __restrict pvy = p.vy.data();
      const double* __restrict pvz = p.vz.data();
      for (std::size_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
        const double c = cp[i] * inv_vc;
        spread(kv, vbase[i] - ov_off, v_wy[i], v_wz[i], ov, c);
        spread(mv, vbase[i] - ov_off, v_wy[i], v_wz[i], ov, c * pvy[i]);
        spread(kw, wbase[i] - ow_off, w_wy[i], w_wz[i], ow, c);
        spread(mw, wbase[i] - ow_off, w_wy[i], w_wz[i], ow, c * pvz[i]);
      }
    }
    const auto& s = gas.band_start;
    const auto& b0 = gas.band_k0;
    const auto& b1 = gas.band_k1;
    reduce_bands(blk, s, b0, b1, 0, nv, nz, gas.kv.data(), threads);
    reduce_bands(blk, s, b0, b1, nv, nv, nz, gas.mv.data(), threads);
    reduce_bands(blk, s, b0, b1, 2 * nv, nw, nz + 1, gas.kw.data(), threads);
    reduce_bands(blk, s, b0, b1, 2 * nv + nw, nw, nz + 1, gas.mw.data(), threads);
  }

  const auto t1 = Clock::now();

  // --- Momentum predictor ---
  // u' = u_hat - D grad P', per interior face; convection first-order upwind on the old field.
  const std::vector<double>& e0 = gas.eps_old;
  const std::vector<double>& e1 = gas.eps;
  auto E0 = [&](int j, int k) { return e0[static_cast<std::size_t>(g.cell(j, k))]; };
  auto E1 = [&](int j, int k) { return e1[static_cast<std::size_t>(g.cell(j, k))]; };
  auto V = [&](int j, int k) { return gas.v[static_cast<std::size_t>(g.vface(j, k))]; };
  auto W = [&](int j, int k) { return gas.w[static_cast<std::size_t>(g.wface(j, k))]; };
  auto upwind = [](double flux, double a, double b) { return flux > 0 ? flux * a : flux * b; };
  const double U = inlet_velocity;

  std::vector<double>& v_hat = gas.work.v_hat;  // zero on the boundary faces, never written there
  std::vector<double>& dv = gas.work.dv;
  std::vector<double>& w_hat = gas.work.w_hat;
  std::vector<double>& dw = gas.work.dw;
  for (int k = 0; k < nz; ++k)
    for (int j = 1; j < ny; ++j) {  // interior y-faces (walls: v = 0)
      const std::size_t f = static_cast<std::size_t>(g.vface(j, k));
      const double ef0 = 0.5 * (E0(j - 1, k) + E0(j, k)), ef1 = 0.5 * (E1(j - 1, k) + E1(j, k));
      // y-fluxes at the cell centres j-1 (west) and j (east) of this face's control volume.
      const double fe = E0(j, k) * 0.5 * (V(j, k) + V(j + 1, k));
      const double fw = E0(j - 1, k) * 0.5 * (V(j - 1, k) + V(j, k));
      // z-fluxes at the corners (j dy, (k+1) dz) and (j dy, k dz).
      double fn, vn_up, vn_dn, fs, vs_up, vs_dn;
      if (k + 1 < nz) {
        const double ec = 0.25 * (E0(j - 1, k) + E0(j, k) + E0(j - 1, k + 1) + E0(j, k + 1));
        fn = ec * 0.5 * (W(j - 1, k + 1) + W(j, k + 1));
        vn_up = V(j, k);
        vn_dn = V(j, k + 1);
      } else {  // outlet: zero gradient
        fn = 0.5 * (E0(j - 1, k) * W(j - 1, k + 1) + E0(j, k) * W(j, k + 1));
        vn_up = vn_dn = V(j, k);
      }
      if (k > 0) {
        const double ec = 0.25 * (E0(j - 1, k - 1) + E0(j, k - 1) + E0(j - 1, k) + E0(j, k));
        fs = ec * 0.5 * (W(j - 1, k) + W(j, k));
        vs_up = V(j, k - 1);
        vs_dn = V(j, k);
      } else {  // inlet: gas enters with no y-velocity
        fs = U;
        vs_up = 0.0;
        vs_dn = V(j, k);
      }
      const double conv =
          (upwind(fe, V(j, k), V(j + 1, k)) - upwind(fw, V(j - 1, k), V(j, k))) / dy +
          (upwind(fn, vn_up, vn_dn) - upwind(fs, vs_up, vs_dn)) / dz;
      const double a = 1.0 / (ef1 / dt + gas.kv[f] / rho);
      v_hat[f] = a * (ef0 * gas.v[f] / dt - conv + gas.mv[f] / rho);
      dv[f] = a * ef1 / rho;
    }
  for (int k = 1; k <= nz; ++k)
    for (int j = 0; j < ny; ++j) {  // interior z-faces and the outlet face (inlet: w = U/eps)
      const std::size_t f = static_cast<std::size_t>(g.wface(j, k));
      const bool top = k == nz;
      const double ef0 = top ? E0(j, k - 1) : 0.5 * (E0(j, k - 1) + E0(j, k));
      const double ef1 = top ? E1(j, k - 1) : 0.5 * (E1(j, k - 1) + E1(j, k));
      // z-fluxes at the cell centres k-1 (south) and k (north).
      const double fs = E0(j, k - 1) * 0.5 * (W(j, k - 1) + W(j, k));
      const double fn = top ? E0(j, k - 1) * W(j, k) : E0(j, k) * 0.5 * (W(j, k) + W(j, k + 1));
      const double wn_dn = top ? W(j, k) : W(j, k + 1);
      // y-fluxes at the corners ((j+1) dy, k dz) and (j dy, k dz); zero through the walls.
      const int kn = top ? k - 1 : k;
      double fe = 0, fw = 0;
      if (j + 1 < ny) {
        const double ec = 0.25 * (E0(j, k - 1) + E0(j + 1, k - 1) + E0(j, kn) + E0(j + 1, kn));
        fe = ec * 0.5 * (V(j + 1, k - 1) + V(j + 1, kn));
      }
      if (j > 0) {
        const double ec = 0.25 * (E0(j - 1, k - 1) + E0(j, k - 1) + E0(j - 1, kn) + E0(j, kn));
        fw = ec * 0.5 * (V(j, k - 1) + V(j, kn));
      }
      const double we_dn = j + 1 < ny ? W(j + 1, k) : W(j, k);
      const double ww_up = j > 0 ? W(j - 1, k) : W(j, k);
      const double conv = (upwind(fe, W(j, k), we_dn) - upwind(fw, ww_up, W(j, k))) / dy +
                          (upwind(fn, W(j, k), wn_dn) - upwind(fs, W(j, k - 1), W(j, k))) / dz;
      const double a = 1.0 / (ef1 / dt + gas.kw[f] / rho);
      w_hat[f] = a * (ef0 * gas.w[f] / dt - conv + gas.mw[f] / rho);
      dw[f] = a * ef1 / rho;
    }

  // --- Pressure equation and correction ---
  // (sum a) P_C - sum a_nb P_nb = -(eps' - eps)/dt - div(eps' u_hat), a_f = eps'_f D_f / h^2.
  PressureSolver& ps = gas.solver.get();
  const int nc = g.cells();
  // Cells are numbered row by row, so the matrix is banded with half bandwidth ny: a band
  // Cholesky factorisation where that band is narrow (the paper's grid: 15), else Eigen's sparse
  // LDL^T with its fill-reducing ordering.
  const bool banded = gas.band_solver;
  ps.triplets.clear();
  if (banded) ps.band.resize(nc, ny);
  ps.rhs.resize(nc);
  auto coefficient = [&](int row, int col, double value) {
    if (!banded)
      ps.triplets.emplace_back(row, col, value);
    else if (col <= row)
      ps.band.at(row, col) = value;
  };
  auto ev = [&](int j, int k) { return 0.5 * (E1(j - 1, k) + E1(j, k)); };  // y-face eps'
  auto ew = [&](int j, int k) { return k == nz ? E1(j, k - 1) : 0.5 * (E1(j, k - 1) + E1(j, k)); };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      const int c = g.cell(j, k);
      double diag = 0, div = 0;
      if (j + 1 < ny) {  // east face (j+1)
        const std::size_t f = static_cast<std::size_t>(g.vface(j + 1, k));
        const double a = ev(j + 1, k) * dv[f] / (dy * dy);
        diag += a;
        coefficient(c, g.cell(j + 1, k), -a);
        div += ev(j + 1, k) * v_hat[f] / dy;
      }
      if (j > 0) {  // west face (j)
        const std::size_t f = static_cast<std::size_t>(g.vface(j, k));
        const double a = ev(j, k) * dv[f] / (dy * dy);
        diag += a;
        coefficient(c, g.cell(j - 1, k), -a);
        div -= ev(j, k) * v_hat[f] / dy;
      }
      {  // north face (k+1): interior, or the outlet with P = 0 half a cell above the centre
        const std::size_t f = static_cast<std::size_t>(g.wface(j, k + 1));
        if (k + 1 < nz) {
          const double a = ew(j, k + 1) * dw[f] / (dz * dz);
          diag += a;
          coefficient(c, g.cell(j, k + 1), -a);
        } else {
          diag += ew(j, k + 1) * dw[f] / (0.5 * dz * dz);
        }
        div += ew(j, k + 1) * w_hat[f] / dz;
      }
      if (k > 0) {  // south face (k)
        const std::size_t f = static_cast<std::size_t>(g.wface(j, k));
        const double a = ew(j, k) * dw[f] / (dz * dz);
        diag += a;
        coefficient(c, g.cell(j, k - 1), -a);
        div -= ew(j, k) * w_hat[f] / dz;
      } else {  // inlet: fixed superficial flux U
        div -= U / dz;
      }
      coefficient(c, c, diag);
      ps.rhs[c] = -(E1(j, k) - E0(j, k)) / dt - div;
    }
  if (banded) {
    if (!ps.band.factorize())
      throw std::runtime_error(
          "gas: the pressure matrix is not positive definite (NaN in the state?)");
    ps.band.solve(ps.rhs.data());
    for (int c = 0; c < nc; ++c) gas.p[static_cast<std::size_t>(c)] = ps.rhs[c];
  } else {
    ps.matrix.resize(nc, nc);
    ps.matrix.setFromTriplets(ps.triplets.begin(), ps.triplets.end());
    if (!ps.analysed) {
      ps.ldlt.analyzePattern(ps.matrix);
      ps.analysed = true;
    }
    ps.ldlt.factorize(ps.matrix);
    if (ps.ldlt.info() != Eigen::Success)
      throw std::runtime_error(
          "gas: the pressure matrix could not be factorised (NaN in the state?)");
    ps.solution = ps.ldlt.solve(ps.rhs);
    for (int c = 0; c < nc; ++c) gas.p[static_cast<std::size_t>(c)] = ps.solution[c];
  }
  auto P = [&](int j, int k) { return gas.p[static_cast<std::size_t>(g.cell(j, k))]; };

  for (int k = 0; k < nz; ++k)
    for (int j = 0; j <= ny; ++j) {
      const std::size_t f = static_cast<std::size_t>(g.vface(j, k));
      gas.v[f] = (j == 0 || j == ny) ? 0.0 : v_hat[f] - dv[f] * (P(j, k) - P(j - 1, k)) / dy;
    }
  for (int j = 0; j < ny; ++j) {
    gas.w[static_cast<std::size_t>(g.wface(j, 0))] = U / E1(j, 0);
    for (int k = 1; k <= nz; ++k) {
      const std::size_t f = static_cast<std::size_t>(g.wface(j, k));
      gas.w[f] = k == nz ? w_hat[f] - dw[f] * (0.0 - P(j, k - 1)) / (0.5 * dz)
                         : w_hat[f] - dw[f] * (P(j, k) - P(j, k - 1)) / dz;
    }
  }

  const auto t2 = Clock::now();

  // --- Force on the particles, diagnostics ---
  // Pressure gradient at the faces: walls 0; outlet against P = 0 half a cell up; inlet against the
  // pressure extrapolated to z = 0.
  std::vector<double>& gpy = gas.work.gpy;  // zero on the wall faces, never written there
  std::vector<double>& gpz = gas.work.gpz;
  for (int k = 0; k < nz; ++k)
    for (int j = 1; j < ny; ++j)
      gpy[static_cast<std::size_t>(g.vface(j, k))] = (P(j, k) - P(j - 1, k)) / dy;
  double p_inlet = 0;
  for (int j = 0; j < ny; ++j) {
    const double p_in = nz > 1 ? P(j, 0) + 0.5 * (P(j, 0) - P(j, 1)) : P(j, 0) * 2.0;
    p_inlet += p_in;
    gpz[static_cast<std::size_t>(g.wface(j, 0))] = (P(j, 0) - p_in) / (0.5 * dz);
    for (int k = 1; k < nz; ++k)
      gpz[static_cast<std::size_t>(g.wface(j, k))] = (P(j, k) - P(j, k - 1)) / dz;
    gpz[static_cast<std::size_t>(g.wface(j, nz))] = (0.0 - P(j, nz - 1)) / (0.5 * dz);
  }
  if (p.ext_fx.size() != n) {
    p.ext_fx.assign(n, 0.0);
    p.ext_fy.assign(n, 0.0);
    p.ext_fz.assign(n, 0.0);
  }
  double drag_y = 0, drag_z = 0;
  {
    const int* __restrict vbase = st.v_base.data();
    const int* __restrict wbase = st.w_base.data();
    const double* __restrict v_wy = st.v_wy.data();
    const double* __restrict v_wz = st.v_wz.data();
    const double* __restrict w_wy = st.w_wy.data();
    const double* __restrict w_wz = st.w_wz.data();
    const double* __restrict gv = gas.v.data();
    const double* __restrict gw = gas.w.data();
    const double* __restrict ggy = gpy.data();
    const double* __restrict ggz = gpz.data();
    const double* __restrict c = cp.data();
    const double* __restrict pr = p.radius.data();
    const double* __restrict pvx = p.vx.data();
    const double* __restrict pvy = p.vy.data();
    const double* __restrict pvz = p.vz.data();
    double* __restrict efx = p.ext_fx.data();
    double* __restrict efy = p.ext_fy.data();
    double* __restrict efz = p.ext_fz.data();
#pragma omp parallel for simd schedule(static) num_threads(threads) reduction(+ : drag_y, drag_z)
    for (std::size_t i = 0; i < n; ++i) {
      const double gy = interp(gv, vbase[i], v_wy[i], v_wz[i], ov);
      const double gz = interp(gw, wbase[i], w_wy[i], w_wz[i], ow);
      const double dpy = interp(ggy, vbase[i], v_wy[i], v_wz[i], ov);
      const double dpz = interp(ggz, wbase[i], w_wy[i], w_wz[i], ow);
      const double r = pr[i];
      const double vol = 4.0 / 3.0 * M_PI * r * r * r;
      const double fy = c[i] * (gy - pvy[i]), fz = c[i] * (gz - pvz[i]);
      drag_y += fy;
      drag_z += fz;
      efx[i] = -c[i] * pvx[i];  // the depth-averaged gas has no X velocity
      efy[i] = fy - vol * dpy;
      efz[i] = fz - vol * dpz;
    }
  }

  GasStats& s = gas.stats;
  s.inlet_velocity = U;
  s.pressure_drop = p_inlet / ny;
  s.drag_y = drag_y;
  s.drag_z = drag_z;
  double dgy = 0, dgz = 0, my = 0, mz = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j <= ny; ++j) {
      const std::size_t f = static_cast<std::size_t>(g.vface(j, k));
      dgy -= (gas.kv[f] * gas.v[f] - gas.mv[f]) * vc;
      if (j > 0 && j < ny) my += rho * ev(j, k) * gas.v[f] * vc;
    }
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j < ny; ++j) {
      const std::size_t f = static_cast<std::size_t>(g.wface(j, k));
      dgz -= (gas.kw[f] * gas.w[f] - gas.mw[f]) * vc;
      if (k > 0 && k < nz) mz += rho * ew(j, k) * gas.w[f] * vc;
    }
  s.drag_on_gas_y = dgy;
  s.drag_on_gas_z = dgz;
  s.momentum_y = my;
  s.momentum_z = mz;
  // Continuity residual of the corrected field, per cell, times dt (dimensionless).
  double res = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      const double fe = j + 1 < ny ? ev(j + 1, k) * V(j + 1, k) : 0.0;
      const double fw = j > 0 ? ev(j, k) * V(j, k) : 0.0;
      const double fn = ew(j, k + 1) * W(j, k + 1);
      const double fs = k > 0 ? ew(j, k) * W(j, k) : U;
      const double r = (E1(j, k) - E0(j, k)) / dt + (fe - fw) / dy + (fn - fs) / dz;
      res = std::max(res, std::fabs(r) * dt);
    }
  s.mass_residual = res;
  ++s.steps;
  const auto t3 = Clock::now();
  s.coupling_seconds += std::chrono::duration<double>((t1 - t0) + (t3 - t2)).count();
  s.solve_seconds += std::chrono::duration<double>(t2 - t1).count();
}

}  // namespace sim
