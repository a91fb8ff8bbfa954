#include "sim/state_check.h"

#include "sim/case.h"
#include "sim/parameters.h"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <vector>

namespace sim {
namespace {

// Limits of a sane state, wide enough for every case a case file can describe.
constexpr double kMaxLength = 1000;  // m, a box side
constexpr double kMaxDt = 1e-2;      // s, far above any stable step of a case
constexpr double kMaxTime = 1e9;     // s
constexpr double kMaxGravity = 1e3;  // m/s^2
constexpr int kMaxGasEvery = 1000;   // time.gas_every's range
constexpr std::int32_t kMaxGroup = 1 << 20;

std::string number(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

bool finite_in(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

// The problems of one check list, the first one kept.
class Problems {
 public:
  bool any() const { return !first_.empty(); }
  const std::string& first() const { return first_; }
  void add(const std::string& what) {
    if (first_.empty()) first_ = what;
  }
  template <class V>
  void length(const char* name, const V& v, std::size_t want) {
    if (v.size() != want)
      add(std::string(name) + " holds " + std::to_string(v.size()) + " values, not " +
          std::to_string(want));
  }
  void scalar(const char* name, double v, double lo, double hi) {
    if (!finite_in(v, lo, hi))
      add(std::string(name) + " = " + number(v) + " is not in [" + number(lo) + ", " + number(hi) +
          "]");
  }
  // Every value of v finite (and in [lo, hi]).
  void values(const char* name, const std::vector<double>& v, double lo = -INFINITY,
              double hi = INFINITY) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!finite_in(v[i], lo, hi)) {
        add(std::string(name) + "[" + std::to_string(i) + "] = " + number(v[i]) +
            (std::isfinite(lo) || std::isfinite(hi)
                 ? " is not in [" + number(lo) + ", " + number(hi) + "]"
                 : std::string(" is not finite")));
        return;
      }
  }

 private:
  std::string first_;
};

void check_scalars(const State& s, Problems& p) {
  p.scalar("box.lx", s.box.lx, 1e-9, kMaxLength);
  p.scalar("box.ly", s.box.ly, 1e-9, kMaxLength);
  p.scalar("box.lz", s.box.lz, 1e-9, kMaxLength);
  p.scalar("dt", s.dt, 1e-15, kMaxDt);
  p.scalar("time", s.time, 0, kMaxTime);
  p.scalar("step", static_cast<double>(s.step), 0, 1e15);
  p.scalar("g0", s.g0, 0, kMaxGravity);
  p.scalar("skin", s.skin, 0, kMaxLength);
  p.scalar("controls.angle_deg", s.controls.angle_deg, kAngleRange.lo, kAngleRange.hi);
  p.scalar("controls.inlet_velocity", s.controls.inlet_velocity, kInletVelocityRange.lo,
           kInletVelocityRange.hi);
  const ContactLaw& law = s.law;
  for (const auto& [name, v] : {std::pair<const char*, double>{"law.k_n", law.k_n},
                                {"law.k_t", law.k_t},
                                {"law.c_n_pp", law.c_n_pp},
                                {"law.c_t_pp", law.c_t_pp},
                                {"law.c_n_pw", law.c_n_pw},
                                {"law.c_t_pw", law.c_t_pw},
                                {"law.mu_pp", law.mu_pp},
                                {"law.mu_pw", law.mu_pw},
                                {"law.mu_fb", law.mu_fb},
                                {"law.mu_r", law.mu_r}})
    p.scalar(name, v, 0, 1e15);
  if (s.gas_on) {
    p.scalar("gas_every", s.gas_every, 1, kMaxGasEvery);
    p.scalar("gas_step0", static_cast<double>(s.gas_step0), 0, static_cast<double>(s.step));
    p.scalar("gas_time0", s.gas_time0, 0, s.time);
  }
  for (const InletPoint& point : s.inlet_schedule) {
    p.scalar("inlet.schedule time", point.t, 0, kMaxTime);
    p.scalar("inlet.schedule velocity", point.u, kInletVelocityRange.lo, kInletVelocityRange.hi);
  }
}

void check_particles(const State& s, Problems& p) {
  const Particles& q = s.particles;
  const std::size_t n = q.x.size();
  if (n == 0 || n > static_cast<std::size_t>(kMaxParticles))
    p.add("the particle count " + std::to_string(n) + " is not in 1.." +
          std::to_string(kMaxParticles));
  for (const auto& [name, v] : {std::pair<const char*, const std::vector<double>*>{"p.y", &q.y},
                                {"p.z", &q.z},
                                {"p.vx", &q.vx},
                                {"p.vy", &q.vy},
                                {"p.vz", &q.vz},
                                {"p.wx", &q.wx},
                                {"p.wy", &q.wy},
                                {"p.wz", &q.wz},
                                {"p.fx", &q.fx},
                                {"p.fy", &q.fy},
                                {"p.fz", &q.fz},
                                {"p.tx", &q.tx},
                                {"p.ty", &q.ty},
                                {"p.tz", &q.tz},
                                {"p.radius", &q.radius},
                                {"p.inv_mass", &q.inv_mass},
                                {"p.inv_inertia", &q.inv_inertia}})
    p.length(name, *v, n);
  for (const auto& [name, v] :
       {std::pair<const char*, const std::vector<double>*>{"p.ext_fx", &q.ext_fx},
        {"p.ext_fy", &q.ext_fy},
        {"p.ext_fz", &q.ext_fz}})
    if (!v->empty()) p.length(name, *v, n);
  p.length("p.group", q.group, n);
  p.length("p.id", q.id, n);
  p.length("p.wall_history", q.wall_history, n * kWallHistory);
  p.length("p.wall_touch", q.wall_touch, n);
  if (p.any()) return;
  for (const auto& [name, v] : {std::pair<const char*, const std::vector<double>*>{"p.vx", &q.vx},
                                {"p.vy", &q.vy},
                                {"p.vz", &q.vz},
                                {"p.wx", &q.wx},
                                {"p.wy", &q.wy},
                                {"p.wz", &q.wz},
                                {"p.fx", &q.fx},
                                {"p.fy", &q.fy},
                                {"p.fz", &q.fz},
                                {"p.tx", &q.tx},
                                {"p.ty", &q.ty},
                                {"p.tz", &q.tz},
                                {"p.ext_fx", &q.ext_fx},
                                {"p.ext_fy", &q.ext_fy},
                                {"p.ext_fz", &q.ext_fz},
                                {"p.wall_history", &q.wall_history}})
    p.values(name, *v);
  const double largest = std::min({s.box.lx, s.box.ly, s.box.lz});
  p.values("p.radius", q.radius, 1e-12, largest);
  p.values("p.inv_mass", q.inv_mass, 1e-300, 1e300);
  p.values("p.inv_inertia", q.inv_inertia, 1e-300, 1e300);
  if (!finite_in(q.uniform_inv_mass, 0, 1e300))
    p.add("p.uniform_inv_mass = " + number(q.uniform_inv_mass) + " is not finite and >= 0");
  if (p.any()) return;
  for (std::size_t i = 0; i < n; ++i)
    if (!inside(s.box, q.x[i], q.y[i], q.z[i], q.radius[i])) {
      p.add("particle " + std::to_string(i) + " at (" + number(q.x[i]) + ", " + number(q.y[i]) +
            ", " + number(q.z[i]) + ") m is outside the box");
      return;
    }
  std::vector<std::uint8_t> seen(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t id = q.id[i];
    if (id < 0 || static_cast<std::size_t>(id) >= n || seen[static_cast<std::size_t>(id)]) {
      p.add("p.id[" + std::to_string(i) + "] = " + std::to_string(id) +
            " is not a distinct identity in 0.." + std::to_string(n - 1));
      return;
    }
    seen[static_cast<std::size_t>(id)] = 1;
    if (q.group[i] < 0 || q.group[i] >= kMaxGroup) {
      p.add("p.group[" + std::to_string(i) + "] = " + std::to_string(q.group[i]) +
            " is not in 0.." + std::to_string(kMaxGroup - 1));
      return;
    }
    if (q.wall_touch[i] >= (1u << 6)) {
      p.add("p.wall_touch[" + std::to_string(i) + "] names a seventh wall");
      return;
    }
  }
}

// The neighbour list: rows in order, partners j > i and in range, the owners, the force blocks and
// their bands exactly as a rebuild lays them out (neighbor_list.cpp, step 5).
void check_neighbors(const State& s, Problems& p) {
  const NeighborList& nl = s.neighbors;
  const std::size_t n = s.particles.x.size();
  if (nl.row_start.size() != n + 1) {
    p.add("nl.row_start holds " + std::to_string(nl.row_start.size()) + " values, not " +
          std::to_string(n + 1) + " (the particles + 1)");
    return;
  }
  const std::size_t pairs = nl.partner.size();
  if (nl.row_start[0] != 0 || nl.row_start[n] != pairs) {
    p.add("nl.row_start does not run from 0 to the " + std::to_string(pairs) + " pairs");
    return;
  }
  p.length("nl.owner", nl.owner, pairs);
  p.length("nl.hx", nl.hx, pairs);
  p.length("nl.hy", nl.hy, pairs);
  p.length("nl.hz", nl.hz, pairs);
  p.length("nl.contact", nl.contact, pairs);
  p.length("nl.x0", nl.x0, n);
  p.length("nl.y0", nl.y0, n);
  p.length("nl.z0", nl.z0, n);
  if (p.any()) return;
  for (std::size_t i = 0; i < n; ++i)
    if (nl.row_start[i + 1] < nl.row_start[i] || nl.row_start[i + 1] > pairs) {
      p.add("nl.row_start[" + std::to_string(i + 1) + "] = " + std::to_string(nl.row_start[i + 1]) +
            " does not ascend within the " + std::to_string(pairs) + " pairs");
      return;
    }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
      const std::uint32_t j = nl.partner[k];
      if (j <= i || j >= n || (k > nl.row_start[i] && j <= nl.partner[k - 1])) {
        p.add("nl.partner[" + std::to_string(k) + "] = " + std::to_string(j) +
              " is not an ascending particle index above its owner " + std::to_string(i));
        return;
      }
      if (nl.owner[k] != i) {
        p.add("nl.owner[" + std::to_string(k) + "] = " + std::to_string(nl.owner[k]) +
              " is not its row " + std::to_string(i));
        return;
      }
    }
  }
  p.values("nl.hx", nl.hx);
  p.values("nl.hy", nl.hy);
  p.values("nl.hz", nl.hz);
  p.values("nl.x0", nl.x0);
  p.values("nl.y0", nl.y0);
  p.values("nl.z0", nl.z0);
  p.scalar("nl.skin", nl.skin, 0, kMaxLength);
  for (const double shift : {nl.shift_x, nl.shift_y, nl.shift_z})
    p.scalar("nl.shift", shift, -kMaxLength, kMaxLength);
  const std::size_t nb = (n + kPairBlock - 1) / kPairBlock;
  p.length("nl.block_reach", nl.block_reach, nb);
  p.length("nl.block_cover", nl.block_cover, nb);
  p.length("nl.band_start", nl.band_start, nb + 1);
  if (p.any()) return;
  std::size_t band = 0;
  for (std::size_t b = 0, c = 0; b < nb; ++b) {
    const std::size_t lo = b * kPairBlock, hi = std::min(n, lo + kPairBlock);
    std::uint32_t reach = static_cast<std::uint32_t>(hi - 1);
    for (std::size_t i = lo; i < hi; ++i)
      if (nl.row_start[i + 1] > nl.row_start[i])
        reach = std::max(reach, nl.partner[nl.row_start[i + 1] - 1]);
    if (nl.block_reach[b] != reach) {
      p.add("nl.block_reach[" + std::to_string(b) + "] = " + std::to_string(nl.block_reach[b]) +
            " is not the block's reach " + std::to_string(reach));
      return;
    }
    while (nl.block_reach[c] < lo) ++c;
    if (nl.block_cover[b] != c) {
      p.add("nl.block_cover[" + std::to_string(b) + "] = " + std::to_string(nl.block_cover[b]) +
            " is not " + std::to_string(c));
      return;
    }
    if (nl.band_start[b] != band) {
      p.add("nl.band_start[" + std::to_string(b) + "] = " + std::to_string(nl.band_start[b]) +
            " is not " + std::to_string(band));
      return;
    }
    band += 6 * (reach + 1 - lo);
  }
  if (nl.band_start[nb] != band)
    p.add("nl.band_start[" + std::to_string(nb) + "] = " + std::to_string(nl.band_start[nb]) +
          " is not " + std::to_string(band));
  else if (nl.band.size() != band)
    p.add("nl.band holds " + std::to_string(nl.band.size()) + " values, not " +
          std::to_string(band));
}

void check_gas(const State& s, Problems& p) {
  if (!s.gas_on) return;
  const GasState& g = s.gas;
  const GasGrid& grid = g.grid;
  constexpr int kMaxCellsAcross = 100000;
  if (grid.ny < 1 || grid.nz < 1 || grid.ny > kMaxCellsAcross || grid.nz > kMaxCellsAcross ||
      static_cast<double>(grid.ny) * grid.nz > 1e8) {
    p.add("the gas grid of " + std::to_string(grid.ny) + " x " + std::to_string(grid.nz) +
          " cells is not in 1.." + std::to_string(kMaxCellsAcross) + " each, 1e8 in all");
    return;
  }
  const auto close = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(b); };
  if (!close(grid.ny * grid.dy, s.box.ly) || !close(grid.nz * grid.dz, s.box.lz) ||
      !close(grid.depth, s.box.lx)) {
    p.add("the gas grid (" + std::to_string(grid.ny) + " x " + number(grid.dy) + " m, " +
          std::to_string(grid.nz) + " x " + number(grid.dz) + " m, depth " + number(grid.depth) +
          " m) does not fill the box");
    return;
  }
  if (g.band_solver != (grid.ny <= kBandSolverMaxWidth))
    p.add("gas.band_solver does not match a grid " + std::to_string(grid.ny) + " cells across");
  if (static_cast<int>(g.drag.model) < 0 ||
      static_cast<int>(g.drag.model) > static_cast<int>(DragModel::gidaspow_smooth))
    p.add("gas.drag.model = " + std::to_string(static_cast<int>(g.drag.model)) +
          " is not a drag model");
  const auto ny = static_cast<std::size_t>(grid.ny), nz = static_cast<std::size_t>(grid.nz);
  const std::size_t nc = ny * nz, nv = (ny + 1) * nz, nw = ny * (nz + 1);
  p.length("gas.solid", g.solid, nc);
  p.length("gas.eps", g.eps, nc);
  p.length("gas.eps_old", g.eps_old, nc);
  p.length("gas.p", g.p, nc);
  p.length("gas.v", g.v, nv);
  p.length("gas.kv", g.kv, nv);
  p.length("gas.mv", g.mv, nv);
  p.length("gas.w", g.w, nw);
  p.length("gas.kw", g.kw, nw);
  p.length("gas.mw", g.mw, nw);
  if (p.any()) return;
  p.scalar("gas.density", g.density, 0, 1e6);
  p.scalar("gas.eps_floor", g.eps_floor, 0, 1);
  p.scalar("gas.drag.diameter", g.drag.diameter, 1e-12, kMaxLength);
  p.scalar("gas.drag.density", g.drag.density, 0, 1e6);
  p.scalar("gas.drag.viscosity", g.drag.viscosity, 0, 1e6);
  p.values("gas.solid", g.solid, 0, INFINITY);
  p.values("gas.eps", g.eps, 0, 1);
  p.values("gas.eps_old", g.eps_old, 0, 1);
  for (const auto& [name, v] : {std::pair<const char*, const std::vector<double>*>{"gas.p", &g.p},
                                {"gas.v", &g.v},
                                {"gas.w", &g.w},
                                {"gas.kv", &g.kv},
                                {"gas.mv", &g.mv},
                                {"gas.kw", &g.kw},
                                {"gas.mw", &g.mw}})
    p.values(name, *v);
}

}  // namespace

std::string state_problem(const State& s) {
  Problems p;
  check_scalars(s, p);
  if (!p.any()) check_particles(s, p);
  if (!p.any()) check_neighbors(s, p);
  if (!p.any()) check_gas(s, p);
  return p.first();
}

}  // namespace sim
