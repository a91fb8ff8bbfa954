// Lacey index on constructed particle sets with known answers: fully segregated 0, a perfect
// checkerboard at the sampling-cell scale 1 + 1/(n-1)... and a random mixture close to 1.
#include "sim/analysis/mixing.h"
#include "sim/random.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

sim::Snapshot column_of(int per_side) {
  sim::Snapshot s;
  s.box.lx = 0.02;
  s.box.ly = 0.1;
  s.box.lz = 0.2;
  for (int k = 0; k < 2 * per_side; ++k)
    for (int j = 0; j < per_side; ++j) {
      s.x.push_back(0.01);
      s.y.push_back((j + 0.5) * s.box.ly / per_side);
      s.z.push_back((k + 0.5) * s.box.lz / (2 * per_side));
      s.group.push_back(0);
    }
  return s;
}

TEST(Lacey, SegregatedIsZero) {
  sim::Snapshot s = column_of(40);
  for (std::size_t i = 0; i < s.size(); ++i) s.group[i] = s.z[i] < 0.1 ? 0 : 1;
  // 5 x 20 sampling cells: every cell is all one group.
  EXPECT_NEAR(sim::lacey_index(s, 5, 20), 0.0, 1e-12);
}

TEST(Lacey, RandomIsNearOne) {
  sim::Snapshot s = column_of(40);
  sim::Random rng(7);
  for (auto& g : s.group) g = rng.uniform() < 0.5 ? 0 : 1;
  // 3200 particles in 100 cells (32 each): the index of a random mixture scatters about 1 with
  // a standard deviation of about sqrt(2/100) = 0.14 (chi-square of 99 degrees of freedom).
  EXPECT_NEAR(sim::lacey_index(s, 5, 20), 1.0, 0.45);
}

TEST(Lacey, UniformIsAboveRandom) {
  sim::Snapshot s = column_of(40);
  for (std::size_t i = 0; i < s.size(); ++i) s.group[i] = static_cast<int>(i % 2);
  // Every cell holds exactly half of each: S^2 = 0, M = S0^2 / (S0^2 - SR^2) = 1 + 1/(n-1).
  EXPECT_NEAR(sim::lacey_index(s, 5, 20), 1.0 + 1.0 / 31.0, 1e-12);
}

TEST(Lacey, OneGroupIsUndefined) {
  const sim::Snapshot s = column_of(10);
  EXPECT_TRUE(std::isnan(sim::lacey_index(s, 5, 20)));
}

}  // namespace
