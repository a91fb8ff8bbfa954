#include "sim/analysis/bubble_volume.h"

#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace sim {

namespace {

// The 3-D voids met so far, labelled on demand from their seeds (a flood fill across faces).
struct Voids {
  const GasField3& g;
  double eps;
  std::vector<int> label;  // per cell: its void, -1 not yet reached (or not a void cell)
  std::vector<std::size_t> cells;
  std::vector<bool> open;  // reaches the top row

  Voids(const GasField3& gas, double bubble_eps)
      : g(gas), eps(bubble_eps), label(gas.eps.size(), -1) {}

  bool in_void(std::size_t c) const { return g.eps[c] >= eps; }

  // The void holding cell c (a void cell), labelled now if it was not.
  int of(std::size_t c) {
    if (label[c] >= 0) return label[c];
    const int id = static_cast<int>(cells.size());
    cells.push_back(0);
    open.push_back(false);
    std::vector<std::size_t> stack = {c};
    label[c] = id;
    const auto nx = static_cast<std::size_t>(g.nx), ny = static_cast<std::size_t>(g.ny);
    const auto nz = static_cast<std::size_t>(g.nz);
    while (!stack.empty()) {
      const std::size_t q = stack.back();
      stack.pop_back();
      ++cells[static_cast<std::size_t>(id)];
      const std::size_t i = q % nx, j = (q / nx) % ny, k = q / (nx * ny);
      if (k + 1 == nz) open[static_cast<std::size_t>(id)] = true;
      const auto visit = [&](std::size_t n) {
        if (label[n] < 0 && in_void(n)) {
          label[n] = id;
          stack.push_back(n);
        }
      };
      if (i > 0) visit(q - 1);
      if (i + 1 < nx) visit(q + 1);
      if (j > 0) visit(q - nx);
      if (j + 1 < ny) visit(q + nx);
      if (k > 0) visit(q - nx * ny);
      if (k + 1 < nz) visit(q + nx * ny);
    }
    return id;
  }
};

}  // namespace

void measure_volumes(std::vector<Bubble>& bubbles, const GasField3& g, double bubble_eps) {
  const std::size_t n = static_cast<std::size_t>(g.nx) * g.ny * g.nz;
  if (g.nx <= 0 || g.ny <= 0 || g.nz <= 0 || g.eps.size() != n || !(g.dx > 0) || !(g.dy > 0) ||
      !(g.dz > 0) || g.slice >= g.nx)
    throw std::invalid_argument("measure_volumes: a 3-D gas field whose sizes do not match");
  Voids voids(g, bubble_eps);
  const int i0 = g.slice >= 0 ? g.slice : 0, i1 = g.slice >= 0 ? g.slice + 1 : g.nx;
  const double cell = g.dx * g.dy * g.dz;
  for (Bubble& b : bubbles) {
    const double r = 0.5 * b.diameter;
    std::vector<bool> holds;  // per void: a seed of this bubble lies in it
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j) {
        if (std::hypot((j + 0.5) * g.dy - b.y, (k + 0.5) * g.dz - b.z) > r) continue;
        for (int i = i0; i < i1; ++i) {
          const auto c = static_cast<std::size_t>((k * g.ny + j) * g.nx + i);
          if (!voids.in_void(c)) continue;
          const auto id = static_cast<std::size_t>(voids.of(c));
          if (holds.size() <= id) holds.resize(id + 1, false);
          holds[id] = true;
        }
      }
    double volume = 0;
    for (std::size_t id = 0; id < holds.size(); ++id) {
      if (!holds[id]) continue;
      if (voids.open[id]) {
        volume = std::numeric_limits<double>::quiet_NaN();
        break;
      }
      volume += static_cast<double>(voids.cells[id]) * cell;
    }
    b.volume = volume;
  }
}

double volume_diameter(double v) { return std::cbrt(6.0 * v / std::numbers::pi); }

}  // namespace sim
