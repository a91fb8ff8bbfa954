// The void classifier (sim/analysis/voids.h) of the bubbles experiment on constructed void-fraction
// fields.
#include "sim/analysis/voids.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// 15 x 100 cells of 10 mm (W = 0.15 m), a dense bed (eps 0.42) up to 0.4 m, gas above.
sim::GasField bed() {
  sim::GasField g;
  g.ny = 15;
  g.nz = 100;
  g.dy = g.dz = 0.01;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) g.eps.push_back((k + 0.5) * g.dz < 0.4 ? 0.42 : 1.0);
  return g;
}

void open_void(sim::GasField& g, int j0, int j1, int k0, int k1) {
  for (int k = k0; k < k1; ++k)
    for (int j = j0; j < j1; ++j) g.eps[static_cast<std::size_t>(k * g.ny + j)] = 0.95;
}

TEST(ClassifyVoids, DenseBedHasNone) {
  EXPECT_EQ(sim::classify_voids(bed(), 0.4, 0, 0.15), sim::VoidKind::none);
}

TEST(ClassifyVoids, ANarrowVoidIsABubble) {
  sim::GasField g = bed();
  open_void(g, 2, 6, 10, 14);  // 4 of 15 columns
  EXPECT_EQ(sim::classify_voids(g, 0.4, 0, 0.15), sim::VoidKind::bubbles);
}

TEST(ClassifyVoids, AWideVoidInTheBedIsASlug) {
  sim::GasField g = bed();
  open_void(g, 2, 13, 15, 20);  // 11 of 15 columns = 0.73 W, off the distributor
  EXPECT_EQ(sim::classify_voids(g, 0.4, 0, 0.15), sim::VoidKind::slug);
}

TEST(ClassifyVoids, AFullWidthGapAtTheDistributorIsAPlug) {
  sim::GasField g = bed();
  open_void(g, 0, 15, 0, 5);  // the bed lifted 50 mm off the distributor
  EXPECT_EQ(sim::classify_voids(g, 0.45, 0, 0.15), sim::VoidKind::plug);
}

TEST(ClassifyVoids, TheFreeboardIsNotAVoid) {
  // Tilted 30 deg, the level surface runs from 0.4 - 0.043 m at the upper wall to 0.4 + 0.043 m
  // at the lower one: the gas above it is freeboard, not a bubble, even where it dips below 0.4 m.
  sim::GasField g = bed();
  const double tan30 = std::tan(30.0 * 3.14159265358979323846 / 180.0);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) {
      const double y = (j + 0.5) * g.dy, z = (k + 0.5) * g.dz;
      g.eps[static_cast<std::size_t>(k * g.ny + j)] = z < 0.4 + (y - 0.075) * tan30 ? 0.42 : 1.0;
    }
  EXPECT_EQ(sim::classify_voids(g, 0.4, 30, 0.15), sim::VoidKind::none);
}

}  // namespace
