// Internal to the 3-D gas's coupling: the trilinear stencils on the cell and face lattices of the
// 3-D grid (the depth-averaged gas's bilinear ones, stencil.h, with X as well), the same weights
// both ways. Inline: the per-particle loops must vectorise.
#pragma once

#include "sim/coupling/stencil.h"
#include "sim/fluid/gas3.h"

namespace sim::coupling {

// Offsets of the upper neighbours along X, Y, Z (0 where the lattice is one node wide).
struct Offsets3 {
  int ox, oy, oz;
};

// Lattice a (-1 the cells, 0..2 the faces normal to that axis): node count along each axis.
inline int nodes(const Grid3& g, int lattice_of, int axis) {
  return g.n[axis] + (lattice_of == axis ? 1 : 0);
}

inline Offsets3 offsets3(const Grid3& g, int lattice_of) {
  const int m0 = nodes(g, lattice_of, 0), m1 = nodes(g, lattice_of, 1),
            m2 = nodes(g, lattice_of, 2);
  return {m0 > 1 ? 1 : 0, m1 > 1 ? m0 : 0, m2 > 1 ? m0 * m1 : 0};
}

// Base node and upper weights of a point on lattice `lattice_of`: nodes at (i + 1/2) h along the
// axes the lattice is centred on, at i h along its own axis.
inline int stencil3(const Grid3& g, int lattice_of, const double inv_h[3], double x, double y,
                    double z, double& wx, double& wy, double& wz) {
  int b[3];
  double* w[3] = {&wx, &wy, &wz};
  const double pos[3] = {x, y, z};
  for (int a = 0; a < 3; ++a)
    lattice(pos[a], inv_h[a], lattice_of == a ? 0.0 : 0.5, nodes(g, lattice_of, a), b[a], *w[a]);
  const int m0 = nodes(g, lattice_of, 0), m1 = nodes(g, lattice_of, 1);
  return (b[2] * m1 + b[1]) * m0 + b[0];
}

inline double interp3(const double* a, int base, double wx, double wy, double wz, Offsets3 o) {
  const double* lo = a + base;
  const double* hi = a + base + o.oz;
  const double lower = (1 - wy) * ((1 - wx) * lo[0] + wx * lo[o.ox]) +
                       wy * ((1 - wx) * lo[o.oy] + wx * lo[o.oy + o.ox]);
  const double upper = (1 - wy) * ((1 - wx) * hi[0] + wx * hi[o.ox]) +
                       wy * ((1 - wx) * hi[o.oy] + wx * hi[o.oy + o.ox]);
  return (1 - wz) * lower + wz * upper;
}

inline void spread3(double* a, int base, double wx, double wy, double wz, Offsets3 o, double q) {
  const double q0 = (1 - wz) * q, q1 = wz * q;
  double* lo = a + base;
  double* hi = a + base + o.oz;
  lo[0] += (1 - wx) * (1 - wy) * q0;
  lo[o.ox] += wx * (1 - wy) * q0;
  lo[o.oy] += (1 - wx) * wy * q0;
  lo[o.oy + o.ox] += wx * wy * q0;
  hi[0] += (1 - wx) * (1 - wy) * q1;
  hi[o.ox] += wx * (1 - wy) * q1;
  hi[o.oy] += (1 - wx) * wy * q1;
  hi[o.oy + o.ox] += wx * wy * q1;
}

}  // namespace sim::coupling
