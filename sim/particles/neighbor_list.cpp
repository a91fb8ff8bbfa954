#include "sim/particles/neighbor_list.h"

#include "sim/particles/particles.h"

#include <omp.h>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include "sim/particles/lanes.h"
#define FLUIDBED_AVX512_SEARCH 1
#endif

#include <algorithm>
#include <cmath>
#include <utility>

namespace sim {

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

// Appends to dst[count...] the particles j in [j0, j1) closer to (xi, yi, zi) than ri + r_j
// (ascending); returns the new count. dst must have room for (j1 - j0) + 8 more entries (the vector
// path stores whole lanes). Pure function of its arguments.
inline std::size_t append_within(const double* __restrict x, const double* __restrict y,
                                 const double* __restrict z, const double* __restrict rad,
                                 std::uint32_t j0, std::uint32_t j1, double xi, double yi,
                                 double zi, double ri, std::uint32_t* __restrict dst,
                                 std::size_t count) {
#ifdef FLUIDBED_AVX512_SEARCH
  const __m512d vx = _mm512_set1_pd(xi), vy = _mm512_set1_pd(yi), vz = _mm512_set1_pd(zi),
                vr = _mm512_set1_pd(ri);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (std::uint32_t j = j0; j < j1; j += 8) {
    const __mmask8 m = first_lanes8(j1 - j);
    const __m512d dx = _mm512_sub_pd(_mm512_maskz_loadu_pd(m, x + j), vx);
    const __m512d dy = _mm512_sub_pd(_mm512_maskz_loadu_pd(m, y + j), vy);
    const __m512d dz = _mm512_sub_pd(_mm512_maskz_loadu_pd(m, z + j), vz);
    const __m512d rc = _mm512_add_pd(vr, _mm512_maskz_loadu_pd(m, rad + j));
    const __m512d d2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)),
                                     _mm512_mul_pd(dz, dz));
    const __mmask8 hit = _mm512_mask_cmp_pd_mask(m, d2, _mm512_mul_pd(rc, rc), _CMP_LT_OQ);
    const __m256i idx = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(j)), lane);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + count),
                        _mm256_maskz_compress_epi32(hit, idx));
    count += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(hit)));
  }
#else
  for (std::uint32_t j = j0; j < j1; ++j) {
    const double ddx = x[j] - xi, ddy = y[j] - yi, ddz = z[j] - zi;
    const double rc = ri + rad[j];
    dst[count] = j;
    count += (ddx * ddx + ddy * ddy + ddz * ddz < rc * rc) ? 1 : 0;
  }
#endif
  return count;
}

// 1. Stable counting sort of the particles by cell: w.order[new index] = old index. Each thread
//    counts and places a contiguous chunk of the particles; a cell's particles from chunk t go
//    after those from chunks before t, so the order is that of the serial stable sort for any
//    thread count.
void sort_by_cell(const Particles& p, const Grid& grid, NeighborScratch& w, int nt) {
  const std::size_t n = p.size();
  const auto ncell = static_cast<std::size_t>(grid.nx) * grid.ny * grid.nz;
  w.cell.resize(n);
  w.order.resize(n);
  w.cell_start.assign(ncell + 1, 0);
  w.fill.assign(ncell * static_cast<std::size_t>(nt), 0);  // per thread: count, then next slot
#pragma omp parallel num_threads(nt)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nth = static_cast<std::size_t>(omp_get_num_threads());  // <= nt
    const std::size_t lo = n * t / nth, hi = n * (t + 1) / nth;
    std::uint32_t* count = w.fill.data() + ncell * t;
    for (std::size_t i = lo; i < hi; ++i) {
      const int c = grid.cell_of(p.x[i], p.y[i], p.z[i]);
      w.cell[i] = c;
      ++count[c];
    }
#pragma omp barrier
    // Cell totals and each chunk's first slot in every cell, cells split among the threads.
#pragma omp for schedule(static)
    for (std::size_t c = 0; c < ncell; ++c) {
      std::uint32_t total = 0;
      for (std::size_t u = 0; u < nth; ++u) {
        const std::uint32_t k = w.fill[ncell * u + c];
        w.fill[ncell * u + c] = total;  // offset within the cell
        total += k;
      }
      w.cell_start[c + 1] = total;
    }
#pragma omp single
    for (std::size_t c = 0; c < ncell; ++c) w.cell_start[c + 1] += w.cell_start[c];
    for (std::size_t i = lo; i < hi; ++i) {
      const auto c = static_cast<std::size_t>(w.cell[i]);
      w.order[w.cell_start[c] + count[c]++] = static_cast<std::uint32_t>(i);
    }
  }
}

// 4. The half list of the sorted particles; returns the number of pairs.
std::size_t build_half_list(const Particles& p, NeighborList& nl, const Grid& grid, double skin,
                            double cutoff, double box_x, int threads) {
  NeighborScratch& w = nl.scratch;
  const std::size_t n = p.size();
  const std::vector<std::uint32_t>& cell_start = w.cell_start;
  const std::vector<int>& sorted_cell = w.sorted_cell;
  // 4. Half list: for particle i in cell c, candidates j > i lie in c (after i), in the cell after
  //    it and in the 12 neighbour cells of the rows above (all have a larger linear index). Rows
  //    are built in thread-contiguous chunks and concatenated in order, so the list does not depend
  //    on the thread count. Candidates are written unconditionally and kept by advancing the count
  //    (no unpredictable branch).
  // Narrow grids (a few cells in x, as in a thin bed) merge the forward rows into two ranges; that
  // needs cells wider in x than the largest cutoff, with a margin for the rounding of cell_of.
  const bool merge_rows = grid.nx <= 4 && box_x / grid.nx > 1.001 * cutoff;
  const int nt = std::max(1, threads);
  if (w.partner.size() < static_cast<std::size_t>(nt))
    w.partner.resize(static_cast<std::size_t>(nt));
  std::vector<std::size_t> chunk_size(static_cast<std::size_t>(nt), 0);
  nl.row_start.resize(n + 1);
  nl.row_start[0] = 0;
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num();
    const int nth = omp_get_num_threads();
    const std::size_t lo = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nth);
    const std::size_t hi = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(nth);
    std::vector<std::uint32_t>& out = w.partner[static_cast<std::size_t>(t)];
    if (out.size() < (hi - lo) * 8 + 64) out.resize((hi - lo) * 8 + 64);
    std::size_t count = 0;
    const double* px = p.x.data();
    const double* py = p.y.data();
    const double* pz = p.z.data();
    const double* pr = p.radius.data();
    for (std::size_t i = lo; i < hi; ++i) {
      const int c = sorted_cell[i];
      const int ix = c % grid.nx, iy = (c / grid.nx) % grid.ny, iz = c / (grid.nx * grid.ny);
      const double xi = p.x[i], yi = p.y[i], zi = p.z[i], ri = p.radius[i] + skin;
      // Cells (jx-1..jx+1, jy, jz) are consecutive in the linear index, so each of the five
      // forward rows (dz, dy) is one contiguous particle range.
      const int x_lo = std::max(ix - 1, 0), x_hi = std::min(ix + 1, grid.nx - 1);
      // Candidates j0 .. j1 - 1 (a contiguous range of sorted particles).
      auto search = [&](std::uint32_t j0, std::uint32_t j1) {
        if (j1 <= j0) return;
        if (count + (j1 - j0) + 8 > out.size()) out.resize(2 * (count + (j1 - j0) + 8));
        count = append_within(px, py, pz, pr, j0, j1, xi, yi, zi, ri, out.data(), count);
      };
      if (merge_rows) {
        // Two ranges: the own row from i on with the row above it (dz = 0), and the three rows
        // of the layer above (dz = 1). The cells between the rows of a range are at least a cell
        // away in x, beyond every cutoff, so they add candidates but never pairs.
        const int y_hi = std::min(iy + 1, grid.ny - 1);
        search(static_cast<std::uint32_t>(i + 1),
               cell_start[(iz * grid.ny + y_hi) * grid.nx + x_hi + 1]);
        if (iz + 1 < grid.nz) {
          const int up = (iz + 1) * grid.ny;
          search(cell_start[(up + std::max(iy - 1, 0)) * grid.nx + x_lo],
                 cell_start[(up + y_hi) * grid.nx + x_hi + 1]);
        }
      } else {
        for (int r = 0; r < 5; ++r) {
          const int dz = r < 2 ? 0 : 1;
          const int dy = r == 0 ? 0 : (r == 1 ? 1 : r - 3);
          const int jz = iz + dz, jy = iy + dy;
          if (jz >= grid.nz || jy < 0 || jy >= grid.ny) continue;
          const int row = (jz * grid.ny + jy) * grid.nx;
          search(r == 0 ? static_cast<std::uint32_t>(i + 1) : cell_start[row + x_lo],
                 cell_start[row + x_hi + 1]);
        }
      }
      nl.row_start[i + 1] = static_cast<std::uint32_t>(count);  // local count, fixed below
    }
    chunk_size[static_cast<std::size_t>(t)] = count;
  }
  // Rows within each chunk were recorded as local prefix counts; make them global. Rows come out
  // ascending: cells are visited in ascending linear index and hold contiguous, sorted particles.
  std::size_t total = 0;
  {
    std::size_t offset = 0;
    for (int t = 0; t < nt; ++t) {
      const std::size_t lo = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nt);
      const std::size_t hi = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(nt);
      for (std::size_t i = lo; i < hi; ++i)
        nl.row_start[i + 1] += static_cast<std::uint32_t>(offset);
      offset += chunk_size[static_cast<std::size_t>(t)];
    }
    total = offset;
  }
  nl.partner.resize(total);
  {
    std::size_t offset = 0;
    for (int t = 0; t < nt; ++t) {
      const auto& v = w.partner[static_cast<std::size_t>(t)];
      const auto len = static_cast<std::ptrdiff_t>(chunk_size[static_cast<std::size_t>(t)]);
      std::copy(v.begin(), v.begin() + len,
                nl.partner.begin() + static_cast<std::ptrdiff_t>(offset));
      offset += chunk_size[static_cast<std::size_t>(t)];
    }
  }
  return total;
}

// 5. Force blocks: how far each block's pairs reach, the first block reaching into each, and
//    where each block's band of force sums starts.
void lay_out_force_blocks(NeighborList& nl, std::size_t n, int nt) {
  const std::size_t nb = (n + kPairBlock - 1) / kPairBlock;
  nl.block_reach.resize(nb);
  nl.block_cover.resize(nb);
#pragma omp parallel for schedule(static) num_threads(nt)
  for (std::size_t b = 0; b < nb; ++b) {
    const std::size_t lo = b * kPairBlock, hi = std::min(n, lo + kPairBlock);
    std::uint32_t reach = static_cast<std::uint32_t>(hi - 1);
    for (std::size_t i = lo; i < hi; ++i)
      if (nl.row_start[i + 1] > nl.row_start[i])
        reach = std::max(reach, nl.partner[nl.row_start[i + 1] - 1]);  // rows ascend
    nl.block_reach[b] = reach;
  }
  // The first block reaching into b can only move right as b does (b kPairBlock grows).
  for (std::size_t b = 0, c = 0; b < nb; ++b) {
    while (nl.block_reach[c] < b * kPairBlock) ++c;  // ends at c = b at the latest
    nl.block_cover[b] = static_cast<std::uint32_t>(c);
  }
  // The bands' layout: 6 values per particle from the block's first owner to its reach.
  nl.band_start.resize(nb + 1);
  nl.band_start[0] = 0;
  for (std::size_t b = 0; b < nb; ++b)
    nl.band_start[b + 1] = nl.band_start[b] + 6 * (nl.block_reach[b] + 1 - b * kPairBlock);
  nl.band.resize(nl.band_start[nb]);
}

// owner[k] = i for every pair k of row i. A row is a few pairs long, so a loop per row mispredicts
// its end about once a row; one masked 16-lane store covers a row of up to 16.
void fill_owners(const std::uint32_t* __restrict rs, std::size_t n, std::uint32_t* __restrict owner,
                 int nt) {
#pragma omp parallel for schedule(static) num_threads(nt)
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = static_cast<std::uint32_t>(i);
#ifdef FLUIDBED_AVX512_SEARCH
    const __m512i vi = _mm512_set1_epi32(static_cast<int>(v));
    for (std::uint32_t k = rs[i]; k < rs[i + 1]; k += 16)
      _mm512_mask_storeu_epi32(owner + k, first_lanes16(rs[i + 1] - k), vi);
#else
    std::fill(owner + rs[i], owner + rs[i + 1], v);
#endif
  }
}

// The position of j in partner[r0, r1), or none (the row holds each partner once).
inline std::uint32_t find_in_row(const std::uint32_t* __restrict partner, std::uint32_t r0,
                                 std::uint32_t r1, std::uint32_t j, std::uint32_t none) {
#ifdef FLUIDBED_AVX512_SEARCH
  const __m512i vj = _mm512_set1_epi32(static_cast<int>(j));
  for (std::uint32_t k = r0; k < r1; k += 16) {
    const __mmask16 m = first_lanes16(r1 - k);
    const __mmask16 hit =
        _mm512_mask_cmpeq_epi32_mask(m, _mm512_maskz_loadu_epi32(m, partner + k), vj);
    if (hit) return k + static_cast<std::uint32_t>(__builtin_ctz(static_cast<unsigned>(hit)));
  }
  return none;
#else
  std::uint32_t found = none;
  for (std::uint32_t k = r0; k < r1; ++k) found = partner[k] == j ? k : found;
  return found;
#endif
}

void carry_springs(NeighborList& nl, std::size_t n, std::size_t total, bool have_old, int nt) {
  NeighborScratch& w = nl.scratch;
  // 6. Carry the springs over: each old pair holding one (in contact at the last force evaluation)
  //    is looked up in the new row of the smaller of its new indices. A carried spring whose pair
  //    no longer touches is unflagged by the next force evaluation before it is used, so carrying
  //    it changes nothing; the old pairs are visited in order, so the new rows are read almost in
  //    sequence. A row (a few partners) is searched 16 at a time (find_in_row).
  nl.owner.resize(total);
  for (auto* a : {&nl.hx, &nl.hy, &nl.hz}) a->resize(total);  // valid only where contact = 1
  nl.contact.assign(total, 0);
  fill_owners(nl.row_start.data(), n, nl.owner.data(), nt);
  if (have_old) {
    w.fill.resize(n);  // new index of each old particle
#pragma omp parallel for schedule(static) num_threads(nt)
    for (std::size_t k = 0; k < n; ++k) w.fill[w.order[k]] = static_cast<std::uint32_t>(k);
    const std::size_t old_total = w.old_partner.size();
#pragma omp parallel num_threads(nt)
    {
      const int t = omp_get_thread_num();
      const int nth = omp_get_num_threads();
      const std::size_t q_lo =
          old_total * static_cast<std::size_t>(t) / static_cast<std::size_t>(nth);
      const std::size_t q_hi =
          old_total * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(nth);
      std::vector<std::uint32_t>& held = w.partner[static_cast<std::size_t>(t)];  // free by now
      if (held.size() < q_hi - q_lo) held.resize(q_hi - q_lo);
      std::size_t count = 0;
      for (std::size_t q = q_lo; q < q_hi; ++q) {
        held[count] = static_cast<std::uint32_t>(q);
        count += w.old_contact[q];
      }
      // Local restrict pointers: the stores cannot alias the list's arrays or their addresses.
      const std::uint32_t* __restrict inv = w.fill.data();
      const std::uint32_t* __restrict o_owner = w.old_owner.data();
      const std::uint32_t* __restrict o_partner = w.old_partner.data();
      const double* __restrict o_hx = w.old_hx.data();
      const double* __restrict o_hy = w.old_hy.data();
      const double* __restrict o_hz = w.old_hz.data();
      const std::uint32_t* __restrict rs = nl.row_start.data();
      const std::uint32_t* __restrict partner = nl.partner.data();
      double* __restrict hx = nl.hx.data();
      double* __restrict hy = nl.hy.data();
      double* __restrict hz = nl.hz.data();
      std::uint8_t* __restrict contact = nl.contact.data();
      for (std::size_t m = 0; m < count; ++m) {
        const std::uint32_t q = held[m];
        std::uint32_t i = inv[o_owner[q]], j = inv[o_partner[q]];
        // The old spring is of the old first particle relative to the second.
        const double sign = i < j ? 1.0 : -1.0;
        if (i > j) std::swap(i, j);
        const std::uint32_t found = find_in_row(partner, rs[i], rs[i + 1], j, total);
        if (found == total) continue;  // apart by more than the cutoff: the contact is over
        hx[found] = sign * o_hx[q];
        hy[found] = sign * o_hy[q];
        hz[found] = sign * o_hz[q];
        contact[found] = 1;
      }
    }
  }
}

struct RadiusRange {
  double min = 0, max = 0;
};
RadiusRange radius_range(const Particles& p) {
  if (p.radius.empty()) return {};
  RadiusRange r{p.radius[0], p.radius[0]};
  for (double ri : p.radius) {
    r.min = std::min(r.min, ri);
    r.max = std::max(r.max, ri);
  }
  return r;
}
double common_of(const RadiusRange& r) { return r.min == r.max ? r.max : 0.0; }
}  // namespace

double common_radius(const Particles& p) { return common_of(radius_range(p)); }

void rebuild_neighbor_list(Particles& p, NeighborList& nl, const Box& box, double skin,
                           int threads) {
  const std::size_t n = p.size();
  const RadiusRange radii = radius_range(p);
  const double rmax = std::max(0.0, radii.max);
  const Grid grid = make_grid(box, 2 * rmax + skin);
  NeighborScratch& w = nl.scratch;

  const int nt = std::max(1, threads);
  sort_by_cell(p, grid, w, nt);
  // 2. Keep the old list (old indices) for carrying the springs over.
  const bool have_old = nl.row_start.size() == n + 1;
  std::swap(w.old_partner, nl.partner);
  std::swap(w.old_owner, nl.owner);
  std::swap(w.old_hx, nl.hx);
  std::swap(w.old_hy, nl.hy);
  std::swap(w.old_hz, nl.hz);
  std::swap(w.old_contact, nl.contact);

  // 3. Reorder the particles.
  p.permute(w.order, threads);
  w.sorted_cell.resize(n);
#pragma omp parallel for schedule(static) num_threads(nt)
  for (std::size_t k = 0; k < n; ++k) w.sorted_cell[k] = w.cell[w.order[k]];

  const std::size_t total = build_half_list(p, nl, grid, skin, 2 * rmax + skin, box.lx, nt);
  lay_out_force_blocks(nl, n, nt);
  carry_springs(nl, n, total, have_old, nt);

  for (auto* a : {&nl.x0, &nl.y0, &nl.z0}) a->resize(n);
#pragma omp parallel for schedule(static) num_threads(nt)
  for (std::size_t i = 0; i < n; ++i) {
    nl.x0[i] = p.x[i];
    nl.y0[i] = p.y[i];
    nl.z0[i] = p.z[i];
  }
  nl.skin = skin;
  nl.uniform_radius = common_of(radii);
  nl.shift_x = nl.shift_y = nl.shift_z = 0;
  ++nl.builds;
}

}  // namespace sim
