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
  // "name[i] = value why".
  template <class V>
  void entry(const char* name, std::size_t i, V value, const std::string& why) {
    add(std::string(name) + "[" + std::to_string(i) + "] = " + std::to_string(value) + " " + why);
  }
  // name[i] must be want; false (and the problem) when it is not.
  template <class V, class W>
  bool equal(const char* name, std::size_t i, V value, W want) {
    if (value == static_cast<V>(want)) return true;
    entry(name, i, value, "is not " + std::to_string(want));
    return false;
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
  if (law.hertz) {  // Hertz-Mindlin: stiffness factors > 0 (the kernel divides by k_t)
    for (const auto& [name, v] : {std::pair<const char*, double>{"law.a_pp", law.a_pp},
                                  {"law.a_pw", law.a_pw},
                                  {"law.r_t_pp", law.r_t_pp},
                                  {"law.r_t_pw", law.r_t_pw}})
      p.scalar(name, v, 1e-12, 1e15);
    for (const auto& [name, v] : {std::pair<const char*, double>{"law.g_n_pp", law.g_n_pp},
                                  {"law.g_t_pp", law.g_t_pp},
                                  {"law.g_n_pw", law.g_n_pw},
                                  {"law.g_t_pw", law.g_t_pw}})
      p.scalar(name, v, 0, 1e15);
  }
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
  // The per-particle arrays of doubles: each n long (the gas forces: n, or none without a gas),
  // every value finite; the positions, radii and masses are checked against their ranges below.
  struct Array {
    const char* name;
    std::vector<double> Particles::*member;
    bool optional;
  };
  static constexpr Array kArrays[] = {{"p.y", &Particles::y, false},
                                      {"p.z", &Particles::z, false},
                                      {"p.vx", &Particles::vx, false},
                                      {"p.vy", &Particles::vy, false},
                                      {"p.vz", &Particles::vz, false},
                                      {"p.wx", &Particles::wx, false},
                                      {"p.wy", &Particles::wy, false},
                                      {"p.wz", &Particles::wz, false},
                                      {"p.fx", &Particles::fx, false},
                                      {"p.fy", &Particles::fy, false},
                                      {"p.fz", &Particles::fz, false},
                                      {"p.tx", &Particles::tx, false},
                                      {"p.ty", &Particles::ty, false},
                                      {"p.tz", &Particles::tz, false},
                                      {"p.radius", &Particles::radius, false},
                                      {"p.inv_mass", &Particles::inv_mass, false},
                                      {"p.inv_inertia", &Particles::inv_inertia, false},
                                      {"p.ext_fx", &Particles::ext_fx, true},
                                      {"p.ext_fy", &Particles::ext_fy, true},
                                      {"p.ext_fz", &Particles::ext_fz, true}};
  for (const Array& a : kArrays)
    if (!a.optional || !(q.*a.member).empty()) p.length(a.name, q.*a.member, n);
  p.length("p.group", q.group, n);
  p.length("p.id", q.id, n);
  p.length("p.wall_history", q.wall_history, n * kWallHistory);
  p.length("p.wall_touch", q.wall_touch, n);
  if (p.any()) return;
  for (const Array& a : kArrays) p.values(a.name, q.*a.member);
  p.values("p.wall_history", q.wall_history);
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
    if (id < 0 || static_cast<std::size_t>(id) >= n || seen[static_cast<std::size_t>(id)])
      p.entry("p.id", i, id, "is not a distinct identity in 0.." + std::to_string(n - 1));
    else
      seen[static_cast<std::size_t>(id)] = 1;
    if (q.group[i] < 0 || q.group[i] >= kMaxGroup)
      p.entry("p.group", i, q.group[i], "is not in 0.." + std::to_string(kMaxGroup - 1));
    if (q.wall_touch[i] >= (1u << 6))
      p.entry("p.wall_touch", i, q.wall_touch[i], "names a 7th wall");
    if (p.any()) return;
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
  p.length("nl.contact", nl.contact, pairs);
  // The springs (one a pair) and the reference positions (one a particle), each finite.
  const std::pair<const char*, const std::vector<double>*> springs[] = {
      {"nl.hx", &nl.hx}, {"nl.hy", &nl.hy}, {"nl.hz", &nl.hz}};
  const std::pair<const char*, const std::vector<double>*> references[] = {
      {"nl.x0", &nl.x0}, {"nl.y0", &nl.y0}, {"nl.z0", &nl.z0}};
  for (const auto& [name, v] : springs) p.length(name, *v, pairs);
  for (const auto& [name, v] : references) p.length(name, *v, n);
  if (p.any()) return;
  for (std::size_t i = 0; i < n; ++i)
    if (nl.row_start[i + 1] < nl.row_start[i] || nl.row_start[i + 1] > pairs) {
      p.entry("nl.row_start", i + 1, nl.row_start[i + 1],
              "does not ascend within the " + std::to_string(pairs) + " pairs");
      return;
    }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
      const std::uint32_t j = nl.partner[k];
      if (j <= i || j >= n || (k > nl.row_start[i] && j <= nl.partner[k - 1])) {
        p.entry("nl.partner", k, j,
                "is not an ascending particle index above its owner " + std::to_string(i));
        return;
      }
      if (!p.equal("nl.owner", k, nl.owner[k], i)) return;
    }
  }
  for (const auto& [name, v] : springs) p.values(name, *v);
  for (const auto& [name, v] : references) p.values(name, *v);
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
    if (!p.equal("nl.block_reach", b, nl.block_reach[b], reach)) return;
    while (nl.block_reach[c] < lo) ++c;
    if (!p.equal("nl.block_cover", b, nl.block_cover[b], c) ||
        !p.equal("nl.band_start", b, nl.band_start[b], band))
      return;
    band += 6 * (reach + 1 - lo);
  }
  if (!p.equal("nl.band_start", nb, nl.band_start[nb], band)) return;
  if (nl.band.size() != band)
    p.add("nl.band holds " + std::to_string(nl.band.size()) + " values, not " +
          std::to_string(band));
}

// The 3-D gas: its grid matches the 2-D one and fills the depth, its fields' lengths and ranges.
void check_gas3(const State& s, Problems& p) {
  const GasState& g = s.gas;
  const Grid3& grid = g.g3.grid;
  constexpr double kMostCells = 1e8;
  if (grid.n[0] < 1 || grid.n[1] != g.grid.ny || grid.n[2] != g.grid.nz ||
      static_cast<double>(grid.n[0]) * grid.n[1] * grid.n[2] > kMostCells) {
    p.add("the 3-D gas grid of " + std::to_string(grid.n[0]) + " x " + std::to_string(grid.n[1]) +
          " x " + std::to_string(grid.n[2]) + " cells does not match the gas grid of " +
          std::to_string(g.grid.ny) + " x " + std::to_string(g.grid.nz) +
          " (or exceeds 1e8 cells)");
    return;
  }
  const auto close = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(b); };
  if (!close(grid.n[0] * grid.h[0], s.box.lx) || !close(grid.h[1], g.grid.dy) ||
      !close(grid.h[2], g.grid.dz)) {
    p.add("the 3-D gas grid's cells (" + number(grid.h[0]) + " x " + number(grid.h[1]) + " x " +
          number(grid.h[2]) + " m) do not fill the box");
    return;
  }
  if (g.view_slice >= grid.n[0])
    p.add("gas.view_slice = " + std::to_string(g.view_slice) + " is not a slice of " +
          std::to_string(grid.n[0]) + " cells through the depth");
  if (g.band_solver != (grid.columns() <= kBandSolverMaxWidth))
    p.add("gas.band_solver does not match a 3-D grid of " + std::to_string(grid.columns()) +
          " cells in a layer");
  const auto nc = static_cast<std::size_t>(grid.cells());
  const Gas3& g3 = g.g3;
  struct Field {
    const char* name;
    const std::vector<double>& values;
    std::size_t length;
    double lo, hi;
  };
  const Field fields[] = {{"gas3.solid", g3.solid, nc, 0, INFINITY},
                          {"gas3.eps", g3.eps, nc, 0, 1},
                          {"gas3.eps_old", g3.eps_old, nc, 0, 1},
                          {"gas3.p", g3.p, nc, -INFINITY, INFINITY},
                          {"gas3.u", g3.vel[0], grid.faces(0), -INFINITY, INFINITY},
                          {"gas3.v", g3.vel[1], grid.faces(1), -INFINITY, INFINITY},
                          {"gas3.w", g3.vel[2], grid.faces(2), -INFINITY, INFINITY},
                          {"gas3.ku", g3.k[0], grid.faces(0), -INFINITY, INFINITY},
                          {"gas3.kv", g3.k[1], grid.faces(1), -INFINITY, INFINITY},
                          {"gas3.kw", g3.k[2], grid.faces(2), -INFINITY, INFINITY},
                          {"gas3.mu", g3.m[0], grid.faces(0), -INFINITY, INFINITY},
                          {"gas3.mv", g3.m[1], grid.faces(1), -INFINITY, INFINITY},
                          {"gas3.mw", g3.m[2], grid.faces(2), -INFINITY, INFINITY}};
  for (const Field& f : fields) p.length(f.name, f.values, f.length);
  if (p.any()) return;
  for (const Field& f : fields) p.values(f.name, f.values, f.lo, f.hi);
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
  if (g.three_d) {
    check_gas3(s, p);
    if (p.any()) return;
  } else if (g.band_solver != (grid.ny <= kBandSolverMaxWidth)) {
    p.add("gas.band_solver does not match a grid " + std::to_string(grid.ny) + " cells across");
  }
  if (static_cast<int>(g.drag.model) < 0 ||
      static_cast<int>(g.drag.model) > static_cast<int>(DragModel::gidaspow_smooth))
    p.add("gas.drag.model = " + std::to_string(static_cast<int>(g.drag.model)) +
          " is not a drag model");
  const auto ny = static_cast<std::size_t>(grid.ny), nz = static_cast<std::size_t>(grid.nz);
  const std::size_t nc = ny * nz, nv = (ny + 1) * nz, nw = ny * (nz + 1);
  // Each field: its length (cells, y-faces or z-faces) and its range.
  struct Field {
    const char* name;
    const std::vector<double>& values;
    std::size_t length;
    double lo, hi;
  };
  const Field fields[] = {
      {"gas.solid", g.solid, nc, 0, INFINITY},   {"gas.eps", g.eps, nc, 0, 1},
      {"gas.eps_old", g.eps_old, nc, 0, 1},      {"gas.p", g.p, nc, -INFINITY, INFINITY},
      {"gas.v", g.v, nv, -INFINITY, INFINITY},   {"gas.kv", g.kv, nv, -INFINITY, INFINITY},
      {"gas.mv", g.mv, nv, -INFINITY, INFINITY}, {"gas.w", g.w, nw, -INFINITY, INFINITY},
      {"gas.kw", g.kw, nw, -INFINITY, INFINITY}, {"gas.mw", g.mw, nw, -INFINITY, INFINITY}};
  for (const Field& f : fields) p.length(f.name, f.values, f.length);
  if (p.any()) return;
  p.scalar("gas.density", g.density, 0, 1e6);
  p.scalar("gas.eps_floor", g.eps_floor, 0, 1);
  p.scalar("gas.drag.diameter", g.drag.diameter, 1e-12, kMaxLength);
  p.scalar("gas.drag.density", g.drag.density, 0, 1e6);
  p.scalar("gas.drag.viscosity", g.drag.viscosity, 0, 1e6);
  for (const Field& f : fields) p.values(f.name, f.values, f.lo, f.hi);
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
