// Snapshot: an immutable copy of what drawing and export need, in particle-id order, with no
// pointers into the State. Taken by the simulation thread between steps (a copy, no lock).
#pragma once

#include "sim/diagnostics.h"
#include "sim/state.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace sim {

// The gas on its 2-D grid (docs/model.md section 3), cell-centred, row-major with j across W (Y)
// and k up H (Z): index k * ny + j. Empty (ny = nz = 0) when the gas is off.
struct GasField {
  int ny = 0, nz = 0;                  // cells across W and along H
  double dy = 0, dz = 0;               // cell size, m
  std::vector<double> eps;             // void fraction (after the floor), -
  std::vector<double> pressure;        // P without hydrostatics, Pa
  std::vector<double> uy, uz;          // interstitial gas velocity, m/s (face values averaged)
  std::vector<double> drag_y, drag_z;  // drag of the particles on the gas per volume, N/m^3
  bool empty() const { return eps.empty(); }
  std::size_t cells() const { return eps.size(); }
};

// The 3-D gas (docs/model.md section 3.10) cell-centred, index (k ny + j) nx + i with i through
// the depth: written to the ParaView files in 3-D. Empty for the depth-averaged gas.
struct GasField3 {
  int nx = 0, ny = 0, nz = 0;
  int slice = -1;  // the slice of cells i the 2-D view shows (GasState::view_slice), -1: the mean
  double dx = 0, dy = 0, dz = 0;  // m
  std::vector<double> eps, pressure, ux, uy, uz;
  bool empty() const { return eps.empty(); }
};

// A tracked bubble's path so far: its centroids (column frame, m), oldest first. Drawn on the
// void-fraction map; filled by whoever tracks the bubbles (sim::live_paths).
struct BubblePath {
  int track = 0;
  std::vector<double> y, z;
};

struct Snapshot {
  double time = 0;            // s (the State's sum of dt; files record step * dt, without drift)
  std::int64_t step = 0;      // -
  double dt = 0;              // s, the DEM step (0: unknown, e.g. a snapshot made by hand)
  double angle_deg = 0;       // inclination when taken
  double inlet_velocity = 0;  // m/s
  Box box;
  Vec3 gravity;                     // m/s^2, column frame (docs/model.md section 1)
  double time_since_gas_on = -1;    // s, (step - gas-on step) * dt; -1 while the gas is off
  std::vector<double> x, y, z;      // m
  std::vector<double> vx, vy, vz;   // m/s
  std::vector<double> wx, wy, wz;   // rad/s
  std::vector<double> fx, fy, fz;   // total force of the last step (contacts, gravity, gas), N
  std::vector<double> radius;       // m
  std::vector<std::int32_t> group;  // tracer group
  GasField gas;    // the 2-D view: the depth average, or the slice of output.slice_x
  GasField3 gas3;  // the 3-D gas itself (empty when the gas is depth-averaged)
  Diagnostics diagnostics;
  std::vector<BubblePath> bubble_paths;  // the bubbles tracked in the last tracked snapshot
  std::size_t size() const { return x.size(); }
};

std::shared_ptr<const Snapshot> take_snapshot(const State& state);

// The cell-centred gas field of a gas state (also used by tests).
GasField gas_field(const GasState& gas);

// The cell-centred 3-D field of a 3-D gas state (face velocities averaged); empty when 2-D.
GasField3 gas_field3(const GasState& gas);

// The slice of nx cells of width dx (> 0) through the depth that holds x (m from the back wall,
// clamped into the grid), or -1 (the depth average) for x < 0 or NaN.
int slice_through(double x, double dx, int nx);

// The 2-D view of a 3-D field, cell-centred: eps, pressure and the Y, Z velocity of the slice
// g.slice, or their means over the depth for g.slice < 0 (no drag: a GasField3 holds none); an
// array without nx ny nz values is left 0.
GasField view_of(const GasField3& g);

}  // namespace sim
