#include "sim/particles/neighbor_list.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "sim/particles/particles.h"

namespace sim {

bool needs_rebuild(const Particles& p, const NeighborList& nl) {
  if (nl.x0.size() != p.size()) return true;
  const double lim2 = 0.25 * nl.skin * nl.skin;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = p.x[i] - nl.x0[i], dy = p.y[i] - nl.y0[i], dz = p.z[i] - nl.z0[i];
    if (dx * dx + dy * dy + dz * dz > lim2) return true;
  }
  return false;
}

namespace {

struct Grid {
  int nx = 1, ny = 1, nz = 1;
  double inv_cx = 0, inv_cy = 0, inv_cz = 0;
  int cell_of(double x, double y, double z) const {
    const int ix = std::clamp(static_cast<int>(x * inv_cx), 0, nx - 1);
    const int iy = std::clamp(static_cast<int>(y * inv_cy), 0, ny - 1);
    const int iz = std::clamp(static_cast<int>(z * inv_cz), 0, nz - 1);
    return (iz * ny + iy) * nx + ix;
  }
};

Grid make_grid(const Box& box, double cell) {
  Grid g;
  g.nx = std::max(1, static_cast<int>(box.lx / cell));
  g.ny = std::max(1, static_cast<int>(box.ly / cell));
  g.nz = std::max(1, static_cast<int>(box.lz / cell));
  g.inv_cx = g.nx / box.lx;
  g.inv_cy = g.ny / box.ly;
  g.inv_cz = g.nz / box.lz;
  return g;
}

struct OpenContact {
  std::uint32_t a, b;  // new indices
  PairHistory h;
};

}  // namespace

void rebuild_neighbor_list(Particles& p, NeighborList& nl, const Box& box, double skin,
                           int threads) {
  const std::size_t n = p.size();
  double rmax = 0;
  for (double r : p.radius) rmax = std::max(rmax, r);
  const double cutoff = 2 * rmax + skin;
  const Grid grid = make_grid(box, cutoff);
  const int ncell = grid.nx * grid.ny * grid.nz;

  // 1. Stable counting sort of the particles by cell.
  std::vector<int> cell(n);
  std::vector<std::uint32_t> cell_start(static_cast<std::size_t>(ncell) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = grid.cell_of(p.x[i], p.y[i], p.z[i]);
    ++cell_start[static_cast<std::size_t>(cell[i]) + 1];
  }
  for (int c = 0; c < ncell; ++c) cell_start[c + 1] += cell_start[c];
  std::vector<std::uint32_t> order(n), new_of_old(n);
  {
    std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t k = fill[cell[i]]++;
      order[k] = static_cast<std::uint32_t>(i);
      new_of_old[i] = k;
    }
  }

  // 2. Remember the open contacts (non-zero history) in new indices.
  std::vector<OpenContact> open;
  if (nl.row_start.size() == n + 1) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
        const PairHistory& h = nl.history[k];
        if (h.hx != 0 || h.hy != 0 || h.hz != 0) {
          std::uint32_t a = new_of_old[i], b = new_of_old[nl.partner[k]];
          PairHistory hh = h;
          if (a > b) {  // the history is of the first particle relative to the second
            std::swap(a, b);
            hh = {-h.hx, -h.hy, -h.hz};
          }
          open.push_back({a, b, hh});
        }
      }
  }

  // 3. Reorder the particles.
  p.permute(order);
  std::vector<int> sorted_cell(n);
  for (std::size_t k = 0; k < n; ++k) sorted_cell[k] = cell[order[k]];

  // 4. Half list: for particle i in cell c, candidates j > i lie in c (after i) and in the 13
  //    neighbour cells with a larger linear index. Rows are built in thread-contiguous chunks and
  //    concatenated in order, so the list does not depend on the thread count.
  const int nt = std::max(1, threads);
  std::vector<std::vector<std::uint32_t>> local_partner(static_cast<std::size_t>(nt));
  nl.row_start.assign(n + 1, 0);
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num();
    const int nth = omp_get_num_threads();
    const std::size_t lo = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nth);
    const std::size_t hi = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(nth);
    std::vector<std::uint32_t>& out = local_partner[static_cast<std::size_t>(t)];
    out.clear();
    out.reserve((hi - lo) * 8);
    for (std::size_t i = lo; i < hi; ++i) {
      const int c = sorted_cell[i];
      const int ix = c % grid.nx, iy = (c / grid.nx) % grid.ny, iz = c / (grid.nx * grid.ny);
      const double xi = p.x[i], yi = p.y[i], zi = p.z[i], ri = p.radius[i] + skin;
      for (int dz = 0; dz <= 1; ++dz) {
        const int jz = iz + dz;
        if (jz >= grid.nz) break;
        for (int dy = (dz == 0 ? 0 : -1); dy <= 1; ++dy) {
          const int jy = iy + dy;
          if (jy < 0 || jy >= grid.ny) continue;
          for (int dx = (dz == 0 && dy == 0 ? 0 : -1); dx <= 1; ++dx) {
            const int jx = ix + dx;
            if (jx < 0 || jx >= grid.nx) continue;
            const int cj = (jz * grid.ny + jy) * grid.nx + jx;
            std::uint32_t j0 = cell_start[cj];
            if (cj == c) j0 = static_cast<std::uint32_t>(i + 1);
            for (std::uint32_t j = j0; j < cell_start[cj + 1]; ++j) {
              const double ddx = p.x[j] - xi, ddy = p.y[j] - yi, ddz = p.z[j] - zi;
              const double rc = ri + p.radius[j];
              if (ddx * ddx + ddy * ddy + ddz * ddz < rc * rc) out.push_back(j);
            }
          }
        }
      }
      nl.row_start[i + 1] = static_cast<std::uint32_t>(out.size());  // local count, fixed below
    }
  }
  // Rows within each chunk were recorded as local prefix counts; make them global. Rows come out
  // ascending: cells are visited in ascending linear index and hold contiguous, sorted particles.
  std::size_t total = 0;
  {
    std::size_t offset = 0;
    for (int t = 0; t < nt; ++t) {
      const std::size_t lo = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nt);
      const std::size_t hi = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(nt);
      for (std::size_t i = lo; i < hi; ++i) nl.row_start[i + 1] += static_cast<std::uint32_t>(offset);
      offset += local_partner[static_cast<std::size_t>(t)].size();
    }
    total = offset;
  }
  nl.partner.resize(total);
  {
    std::size_t offset = 0;
    for (int t = 0; t < nt; ++t) {
      const auto& v = local_partner[static_cast<std::size_t>(t)];
      std::copy(v.begin(), v.end(), nl.partner.begin() + static_cast<std::ptrdiff_t>(offset));
      offset += v.size();
    }
  }
// 5. Transposed index: for each j, the pairs in which it is the partner, ascending.
  nl.in_start.assign(n + 1, 0);
  for (std::size_t k = 0; k < total; ++k) ++nl.in_start[nl.partner[k] + 1];
  for (std::size_t j = 0; j < n; ++j) nl.in_start[j + 1] += nl.in_start[j];
  nl.in_pair.resize(total);
  {
    std::vector<std::uint32_t> fill(nl.in_start.begin(), nl.in_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k)
        nl.in_pair[fill[nl.partner[k]]++] = k;
  }

  // 6. Carry the open contacts' history over (a contact always lies within the new cutoff).
  nl.history.assign(total, PairHistory{0, 0, 0});
  nl.force.assign(total, PairForce{0, 0, 0, 0, 0, 0});
  for (const OpenContact& oc : open) {
    const auto first = nl.partner.begin() + nl.row_start[oc.a];
    const auto last = nl.partner.begin() + nl.row_start[oc.a + 1];
    const auto it = std::lower_bound(first, last, oc.b);
    if (it != last && *it == oc.b) nl.history[static_cast<std::size_t>(it - nl.partner.begin())] = oc.h;
  }

  nl.x0 = p.x;
  nl.y0 = p.y;
  nl.z0 = p.z;
  nl.skin = skin;
  ++nl.builds;
}

}  // namespace sim
