// NeighborList: Verlet half list (pairs i < j within r_i + r_j + skin) built on a cell grid,
// with the per-pair tangential spring history.
//
// Pair forces are summed per block of kPairBlock owners (fixed, not per thread) into the block's
// own band of particles [first owner, reach]; each particle then adds the bands that cover it in
// block order. Every parallel loop writes only its own block, rows or particles, and each sum runs
// in a fixed order, so the result is bit-identical for any thread count. Rebuilds sort particles
// by cell (stable counting sort), which keeps neighbours close in memory and the bands short.
#pragma once

#include <cstddef>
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

// Owners per force block (see above): a band of 2048 particles plus its reach (a row of cells, a
// few hundred particles) stays in the L2 cache while its pairs are summed.
inline constexpr std::size_t kPairBlock = 2048;

// Work arrays of a rebuild, kept between rebuilds so that no rebuild allocates (and page-faults).
struct NeighborScratch {
  std::vector<int> cell, sorted_cell;
  std::vector<std::uint32_t> cell_start, fill, order;  // order[new index] = old index
  std::vector<std::uint32_t> old_owner, old_partner;   // the previous list ...
  std::vector<double> old_hx, old_hy, old_hz;          // ... and its springs
  std::vector<std::uint8_t> old_contact;               // ... and which of those springs are valid
  std::vector<std::vector<std::uint32_t>> partner;     // per-thread row chunks
};

// Per-pair data is stored as structure-of-arrays so the force kernel vectorises over pairs.
struct NeighborList {
  std::vector<std::uint32_t>
      row_start;                     // N+1: pairs of particle i are [row_start[i], row_start[i+1])
  std::vector<std::uint32_t> owner;  // i of each pair
  std::vector<std::uint32_t> partner;  // j of each pair, ascending within a row, j > i
  std::vector<double> hx, hy, hz;      // tangential spring: displacement of i relative to j, m
  // 1 where the pair touched at the last force evaluation: only then is its spring h valid (a
  // pair that comes into contact starts from h = 0, whatever h holds).
  std::vector<std::uint8_t> contact;
  // Force blocks: block b holds the pairs of owners [b kPairBlock, (b+1) kPairBlock).
  std::vector<std::uint32_t> block_reach;  // largest particle index its pairs touch
  std::vector<std::uint32_t> block_cover;  // first block whose band reaches into block b
  // Pair force sums per block band: 6 values (f on the particle, sum of n x F_t) per particle of
  // [b kPairBlock, reach]; band b starts at band_start[b] (laid out by the rebuild, written by
  // compute_pair_forces).
  std::vector<double> band;
  std::vector<std::size_t> band_start;
  // Per-pair forces, only when record_pair_forces is set (diagnostics and tests; it costs six
  // stores per pair): force on i (j gets -f) and n x F_t (torque on i is r_i g, on j r_j g), N.
  bool record_pair_forces = false;
  std::vector<double> fx, fy, fz, gx, gy, gz;
  std::vector<double> x0, y0, z0;  // positions at the last build, m
  double skin = 0;                 // skin of the current list, m
  // The radius every particle has, set by the rebuild when all radii are equal (the pair kernel
  // then needs no radius loads), else 0, m.
  double uniform_radius = 0;
  // Reference displacement: pairs stay valid while every particle's displacement since the build
  // differs from it by less than skin/2 (|d_i - d_j| <= |d_i - s| + |d_j - s|, any s). Following
  // the bed's common motion (a rising plug, a sloshing bed) saves rebuilds; walls need no list.
  double shift_x = 0, shift_y = 0, shift_z = 0;  // m
  std::int64_t builds = 0;                       // number of builds so far, -
  NeighborScratch scratch;                       // rebuild workspace (not state)

  std::size_t pairs() const { return partner.size(); }
};

// The radius every particle has, or 0 when they differ (or there are none), m.
double common_radius(const Particles& p);

// Sort the particles by cell, rebuild the list with the given skin, carry the tangential histories
// of open contacts over to the new pairs. threads: OpenMP threads to use (>= 1).
void rebuild_neighbor_list(Particles& p, NeighborList& nl, const Box& box, double skin,
                           int threads);

}  // namespace sim
