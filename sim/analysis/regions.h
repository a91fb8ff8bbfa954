// Connected regions of selected gas cells (4-neighbours) on a GasField's grid: the labelling that
// the void classifier (voids.h) and the bubble tracker (bubbles.h) share; and on a 3-D gas's grid
// (6-neighbours), for the bubbles' volumes (bubble_volume.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sim {

// One connected region. Cells are indices k * ny + j (the GasField layout), in fill order.
struct CellRegion {
  std::vector<std::size_t> cells;
  int j_min = 0, j_max = 0;  // bounding box across W, cell indices (inclusive)
  int k_min = 0, k_max = 0;  // ... along H
  int columns = 0;           // distinct columns j the region occupies (its span across W)
};

struct CellRegions {
  std::vector<int> label;  // per cell: its region's index, -1 for a cell not selected
  std::vector<CellRegion> regions;
};

// The regions of the cells with selected[k * ny + j] != 0, joined across shared faces (not across
// corners: two voids touching at a corner stay two, as the gas cannot pass there). Regions are
// numbered in the order of their first cell, scanning rows k upward and j across each row.
CellRegions label_regions(int ny, int nz, const std::vector<std::uint8_t>& selected);

// The same on a 3-D grid of nx x ny x nz cells, index (k ny + j) nx + i (a GasField3): each
// cell's region (-1 for a cell not selected), and per region its cell count and whether it reaches
// the top layer k = nz - 1.
struct CellRegions3 {
  std::vector<int> label;
  std::vector<std::size_t> cells;
  std::vector<bool> top;
};
CellRegions3 label_regions_3d(int nx, int ny, int nz, const std::vector<std::uint8_t>& selected);

}  // namespace sim
