// The 3-D volume of a tracked bubble (sim/analysis/bubble_volume.h) on constructed 3-D void
// fractions: a sphere's volume whichever slice cuts it, a void open to the freeboard through the
// depth, the depth-averaged view, and nothing for a depth-averaged gas.
#include "sim/analysis/bubble_volume.h"
#include "sim/analysis/bubbles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace {

constexpr double kCell = 0.005;  // m
constexpr double kBed = 0.15;    // bed surface, m

// 24 x 24 x 40 cells of 5 mm (0.12 x 0.12 x 0.2 m): a dense bed (eps 0.42) up to 0.15 m, gas above.
sim::GasField3 bed3() {
  sim::GasField3 g;
  g.nx = g.ny = 24;
  g.nz = 40;
  g.dx = g.dy = g.dz = kCell;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) g.eps.push_back((k + 0.5) * kCell < kBed ? 0.42 : 1.0);
  return g;
}

double& eps(sim::GasField3& g, int i, int j, int k) {
  return g.eps[static_cast<std::size_t>((k * g.ny + j) * g.nx + i)];
}

// Opens the cells whose centres lie within r of (x0, y0, z0); returns their volume.
double sphere(sim::GasField3& g, double x0, double y0, double z0, double r) {
  int open = 0;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        if (std::hypot((i + 0.5) * kCell - x0, (j + 0.5) * kCell - y0, (k + 0.5) * kCell - z0) <
            r) {
          eps(g, i, j, k) = 0.95;
          ++open;
        }
  return open * kCell * kCell * kCell;
}

// The tracker's bubbles of one snapshot of g.
std::vector<sim::BubbleRecord> track(const sim::GasField3& g, double bubble_eps = 0.8) {
  sim::BubbleTrackerSettings s;
  s.bubble_eps = bubble_eps;
  sim::BubbleTracker t(s);
  return t.add(0.1, sim::view_of(g), kBed, 0.0, g.ny * kCell, &g);
}

constexpr double kR = 0.02;  // m: a bubble of D = 40 mm, 8 cells across
const double kSphere = 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;

TEST(BubbleVolume, ASphereHasItsVolumeWhicheverSliceCutsIt) {
  // Centred on slice 12 (x 60-65 mm), the slice's D_b is the sphere's; 10 mm off its middle (the
  // slice at x 70-75 mm), the slice shows a disc of D = 2 sqrt(R^2 - (10 mm)^2) = 0.87 D while
  // the 3-D void is the same sphere. Its cells (centres within R) hold the sphere's volume to the
  // staircase of 5 mm cells: within 6% (D_v within 2%).
  for (const int slice : {12, 14}) {
    sim::GasField3 g = bed3();
    sphere(g, 0.0625, 0.06, 0.07, kR);
    g.slice = slice;
    const std::vector<sim::BubbleRecord> r = track(g);
    ASSERT_EQ(r.size(), 1u) << "slice " << slice;
    const sim::Bubble& b = r[0].bubble;
    EXPECT_NEAR(b.volume, kSphere, 0.06 * kSphere) << "slice " << slice;
    EXPECT_NEAR(sim::volume_diameter(b.volume), 2 * kR, 0.02 * 2 * kR);
    const double off = std::fabs((slice + 0.5) * kCell - 0.0625);
    EXPECT_NEAR(b.diameter, 2 * std::sqrt(kR * kR - off * off), 2 * kCell) << "slice " << slice;
  }
}

TEST(BubbleVolume, AVoidOpenToTheFreeboardThroughTheDepthHasNoVolume) {
  // The sphere of the slice, joined to the freeboard by a chimney in slices 2-4 that the viewed
  // slice (12) does not cut: closed in the slice, open in 3-D.
  sim::GasField3 g = bed3();
  sphere(g, 0.0625, 0.06, 0.07, kR);
  for (int k = 14; k < 30; ++k)  // a channel at x 12.5-22.5 mm from the sphere's height up
    for (int i = 2; i <= 4; ++i) eps(g, i, 12, k) = 0.95;
  for (int i = 2; i <= 12; ++i) eps(g, i, 12, 14) = 0.95;  // across to the sphere
  g.slice = 12;
  const std::vector<sim::BubbleRecord> r = track(g);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(std::isnan(r[0].bubble.volume));
}

TEST(BubbleVolume, TwoVoidsAreMeasuredApartAndTheDepthAverageSeedsEverySlice) {
  // Two spheres side by side across W, in the depth average (slice -1): with bubble_eps 0.5, the
  // average over the depth is above it only through a sphere's middle, and every slice there
  // seeds its own 3-D void. Each volume is that of the cells opened, exactly: at 3 cells of radius
  // the staircase holds 136 cells, 20% above the sphere, so the sphere itself is no yardstick here.
  sim::GasField3 g = bed3();
  const double small = sphere(g, 0.06, 0.03, 0.07, 0.015);
  const double large = sphere(g, 0.06, 0.09, 0.07, kR);
  g.slice = -1;
  // Over 24 cells through the depth a 30-40 mm sphere opens at most 8 of them: the average stays
  // below 0.8, so the view is read at a threshold it crosses.
  const sim::GasField v = sim::view_of(g);
  sim::BubbleTrackerSettings s;
  s.bubble_eps = 0.5;
  sim::BubbleTracker t(s);
  const std::vector<sim::BubbleRecord> r = t.add(0.1, v, kBed, 0.0, g.ny * kCell, &g);
  ASSERT_EQ(r.size(), 2u);
  const sim::Bubble& left = r[0].bubble.y < r[1].bubble.y ? r[0].bubble : r[1].bubble;
  const sim::Bubble& right = r[0].bubble.y < r[1].bubble.y ? r[1].bubble : r[0].bubble;
  EXPECT_NEAR(left.volume, small, 1e-9 * small);
  EXPECT_NEAR(right.volume, large, 1e-9 * large);
  EXPECT_NEAR(small, 136 * kCell * kCell * kCell, 1e-12);
}

TEST(BubbleVolume, ADepthAveragedGasHasNone) {
  sim::GasField3 g = bed3();
  sphere(g, 0.0625, 0.06, 0.07, kR);
  g.slice = 12;
  sim::BubbleTracker t;
  const std::vector<sim::BubbleRecord> r = t.add(0.1, sim::view_of(g), kBed, 0.0, g.ny * kCell);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].bubble.volume, 0.0);
  // A field whose sizes do not match is refused.
  std::vector<sim::Bubble> b = {r[0].bubble};
  g.eps.pop_back();
  EXPECT_THROW(sim::measure_volumes(b, g, 0.8), std::invalid_argument);
}

TEST(BubbleVolume, TheTrackerKeepsTheVolumeThroughItsText) {
  sim::GasField3 g = bed3();
  sphere(g, 0.0625, 0.06, 0.07, kR);
  g.slice = 12;
  sim::BubbleTracker t;
  const double v = t.add(0.1, sim::view_of(g), kBed, 0.0, g.ny * kCell, &g).at(0).bubble.volume;
  ASSERT_GT(v, 0);
  const sim::BubbleTracker back = sim::BubbleTracker::from_text(t.to_text());
  EXPECT_EQ(back.records().at(0).bubble.volume, v);
}

}  // namespace
