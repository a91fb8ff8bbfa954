// NeighborList: Verlet half list (pairs i < j within r_i + r_j + skin) built on a cell grid,
// with the per-pair tangential spring history and per-pair force buffers.
//
// Determinism: every parallel loop writes only its own rows/pairs/particles, and each particle sums
// its pair forces in a fixed order (its own row, then the pairs where it is the partner), so the
// result is bit-identical for any thread count. Rebuilds sort particles by cell (stable counting
// sort), which keeps neighbours close in memory.
#pragma once

#include <cstdint>
#include <vector>

namespace sim {

struct Particles;

struct Box {
  double lx = 0, ly = 0,
         lz = 0;  // the column: 0<=x<=lx (depth D), 0<=y<=ly (width W), 0<=z<=lz (H)
};

// Inside the box up to one radius (further out, a wall contact would overlap by more than half a
// diameter); false for NaN coordinates.
inline bool inside(const Box& b, double x, double y, double z, double r) {
  return x > -r && x < b.lx + r && y > -r && y < b.ly + r && z > -r && z < b.lz + r;
}

// Work arrays of a rebuild, kept between rebuilds so that no rebuild allocates (and page-faults).
struct NeighborScratch {
  std::vector<int> cell, sorted_cell;
  std::vector<std::uint32_t> cell_start, fill, order;     // order[new index] = old index
  std::vector<std::uint32_t> old_row_start, old_partner;  // the previous list ...
  std::vector<double> old_hx, old_hy, old_hz;             // ... and its springs
  std::vector<std::vector<std::uint32_t>> partner;        // per-thread row chunks
};

// Per-pair data is stored as structure-of-arrays so the force kernel vectorises over pairs.
struct NeighborList {
  std::vector<std::uint32_t>
      row_start;                     // N+1: pairs of particle i are [row_start[i], row_start[i+1])
  std::vector<std::uint32_t> owner;  // i of each pair
  std::vector<std::uint32_t> partner;   // j of each pair, ascending within a row, j > i
  std::vector<double> hx, hy, hz;       // tangential spring: displacement of i relative to j, m
  std::vector<double> fx, fy, fz;       // contact force on i this step (j gets -f), N
  std::vector<double> gx, gy, gz;       // n x F_t: torque on i is r_i g, on j is r_j g, N
  std::vector<std::uint32_t> in_start;  // N+1: pairs where particle j is the partner ...
  std::vector<std::uint32_t> in_pair;   // ... their pair indices, ascending
  std::vector<double> x0, y0, z0;       // positions at the last build, m
  double skin = 0;                      // skin of the current list, m
  // Reference displacement: pairs stay valid while every particle's displacement since the build
  // differs from it by less than skin/2 (|d_i - d_j| <= |d_i - s| + |d_j - s|, any s). Following
  // the bed's common motion (a rising plug, a sloshing bed) saves rebuilds; walls need no list.
  double shift_x = 0, shift_y = 0, shift_z = 0;  // m
  std::int64_t builds = 0;                       // number of builds so far, -
  NeighborScratch scratch;                       // rebuild workspace (not state)

  std::size_t pairs() const { return partner.size(); }
};

// Sort the particles by cell, rebuild the list with the given skin, carry the tangential histories
// of open contacts over to the new pairs. threads: OpenMP threads to use (>= 1).
void rebuild_neighbor_list(Particles& p, NeighborList& nl, const Box& box, double skin,
                           int threads);

}  // namespace sim
