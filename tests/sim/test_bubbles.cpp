// The bubble tracker (sim/analysis/bubbles.h) on constructed void-fraction fields whose bubbles,
// motions, coalescences and eruptions are known.
#include "sim/analysis/bubbles.h"
#include "sim/analysis/voids.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace {

constexpr double kCell = 0.005;  // m
constexpr double kBed = 0.4;     // bed surface, m
constexpr double kW = 0.15;      // column width, m

// 30 x 100 cells of 5 mm (W = 0.15 m, H = 0.5 m): a dense bed (eps 0.42) up to 0.4 m, gas above.
sim::GasField bed() {
  sim::GasField g;
  g.ny = 30;
  g.nz = 100;
  g.dy = g.dz = kCell;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) g.eps.push_back((k + 0.5) * g.dz < kBed ? 0.42 : 1.0);
  return g;
}

double& eps(sim::GasField& g, int j, int k) {
  return g.eps[static_cast<std::size_t>(k) * static_cast<std::size_t>(g.ny) +
               static_cast<std::size_t>(j)];
}

// Opens the cells whose centres lie within r of (y0, z0).
void disc(sim::GasField& g, double y0, double z0, double r) {
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      if (std::hypot((j + 0.5) * g.dy - y0, (k + 0.5) * g.dz - z0) < r) eps(g, j, k) = 0.95;
}

void rectangle(sim::GasField& g, int j0, int j1, int k0, int k1) {
  for (int k = k0; k < k1; ++k)
    for (int j = j0; j < j1; ++j) eps(g, j, k) = 0.95;
}

sim::GasField bed_with_disc(double y0, double z0, double r) {
  sim::GasField g = bed();
  disc(g, y0, z0, r);
  return g;
}

// --- Detection ---

TEST(BubbleDetection, ADenseBedHasNoBubble) {
  const sim::BubbleFrame f = sim::detect_bubbles(bed(), kBed, 0, kW);
  EXPECT_TRUE(f.bubbles.empty());
  EXPECT_EQ(f.kind, sim::VoidKind::none);
  EXPECT_EQ(f.pockets, 0);
}

TEST(BubbleDetection, ADiscIsOneBubbleOfItsDiameterAndCentre) {
  // Off the grid's lines on purpose, so the cells do not sit symmetrically about the centre.
  const double y0 = 0.0612, z0 = 0.1837, r = 0.021;
  const sim::BubbleFrame f = sim::detect_bubbles(bed_with_disc(y0, z0, r), kBed, 0, kW);
  ASSERT_EQ(f.bubbles.size(), 1u);
  const sim::Bubble& b = f.bubbles[0];
  EXPECT_NEAR(b.diameter, 2 * r, kCell);
  EXPECT_NEAR(b.area, std::numbers::pi * r * r, 0.1 * std::numbers::pi * r * r);
  EXPECT_NEAR(b.y, y0, 0.5 * kCell);
  EXPECT_NEAR(b.z, z0, 0.5 * kCell);
  EXPECT_NEAR(b.aspect, 1.0, 0.15);
  EXPECT_FALSE(b.wall);
  EXPECT_FALSE(b.distributor);
  EXPECT_EQ(f.kind, sim::VoidKind::bubbles);
}

TEST(BubbleDetection, ACentredDiscHasItsCentreExactly) {
  // Centred on a cell corner: the cells are symmetric about it, so the centroid is exact.
  const sim::BubbleFrame f = sim::detect_bubbles(bed_with_disc(0.075, 0.2, 0.02), kBed, 0, kW);
  ASSERT_EQ(f.bubbles.size(), 1u);
  EXPECT_NEAR(f.bubbles[0].y, 0.075, 1e-12);
  EXPECT_NEAR(f.bubbles[0].z, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(f.bubbles[0].aspect, 1.0);
}

TEST(BubbleDetection, ATallVoidOnTheWallAndDistributorIsFlaggedSo) {
  sim::GasField g = bed();
  rectangle(g, 0, 4, 0, 12);  // 20 mm wide, 60 mm tall, in the corner
  const sim::BubbleFrame f = sim::detect_bubbles(g, kBed, 0, kW);
  ASSERT_EQ(f.bubbles.size(), 1u);
  EXPECT_DOUBLE_EQ(f.bubbles[0].aspect, 3.0);
  EXPECT_TRUE(f.bubbles[0].wall);
  EXPECT_TRUE(f.bubbles[0].distributor);
}

TEST(BubbleDetection, ASlugAcrossTheColumnIsNoBubble) {
  // As classify_voids rates it: >= 0.6 W a slug, full width on the distributor a plug.
  sim::GasField g = bed();
  rectangle(g, 0, 30, 40, 48);  // the full width, 40 mm tall, off the distributor
  const sim::BubbleFrame f = sim::detect_bubbles(g, kBed, 0, kW);
  EXPECT_TRUE(f.bubbles.empty());
  EXPECT_EQ(f.kind, sim::VoidKind::slug);
  EXPECT_TRUE(f.slug());
  EXPECT_EQ(sim::classify_voids(g, kBed, 0, kW), sim::VoidKind::slug);

  sim::GasField p = bed();
  rectangle(p, 0, 30, 0, 6);
  EXPECT_EQ(sim::detect_bubbles(p, kBed + 0.03, 0, kW).kind, sim::VoidKind::plug);
  EXPECT_EQ(sim::classify_voids(p, kBed + 0.03, 0, kW), sim::VoidKind::plug);

  // A bubble beside the slug still counts; the frame is flagged as slugging all the same.
  disc(g, 0.075, 0.1, 0.015);
  const sim::BubbleFrame both = sim::detect_bubbles(g, kBed, 0, kW);
  EXPECT_EQ(both.bubbles.size(), 1u);
  EXPECT_TRUE(both.slug());
}

TEST(BubbleDetection, AVoidOpenToTheSurfaceIsNoBubble) {
  // A disc cutting the surface has erupted: it is part of the freeboard.
  const sim::BubbleFrame f = sim::detect_bubbles(bed_with_disc(0.075, 0.39, 0.02), kBed, 0, kW);
  EXPECT_TRUE(f.bubbles.empty());
  EXPECT_EQ(f.freeboard[static_cast<std::size_t>(78 * 30 + 15)], 1);  // the disc's centre cell
}

TEST(BubbleDetection, TheTiltedFreeboardIsNoBubbleAndAPocketAboveItIsNone) {
  // Tilted 30 deg, the level surface dips 43 mm towards the upper wall: its gas is freeboard, found
  // from the field whatever the plane. Gas closed in by particles thrown above the surface is a
  // pocket, not a bubble.
  sim::GasField g = bed();
  const double tan30 = std::tan(30.0 * std::numbers::pi / 180.0);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) {
      const double y = (j + 0.5) * g.dy, z = (k + 0.5) * g.dz;
      eps(g, j, k) = z < kBed + (y - 0.5 * kW) * tan30 ? 0.42 : 1.0;
    }
  sim::BubbleFrame f = sim::detect_bubbles(g, kBed, 30, kW);
  EXPECT_TRUE(f.bubbles.empty());
  EXPECT_EQ(f.pockets, 0);
  // A ring of particles at z = 0.46 m (well above the surface) around 2 x 2 gas cells.
  for (int k = 90; k < 94; ++k)
    for (int j = 12; j < 16; ++j)
      eps(g, j, k) = (k == 90 || k == 93 || j == 12 || j == 15) ? 0.5 : 1;
  f = sim::detect_bubbles(g, kBed, 30, kW);
  EXPECT_TRUE(f.bubbles.empty());
  EXPECT_EQ(f.pockets, 1);
  // The same ring sunk into the bed holds a bubble.
  sim::GasField h = bed();
  rectangle(h, 13, 15, 41, 43);
  f = sim::detect_bubbles(h, kBed, 0, kW);
  EXPECT_EQ(f.bubbles.size(), 1u);
  EXPECT_EQ(f.pockets, 0);
}

TEST(BubbleDetection, RejectsUnusableInput) {
  EXPECT_THROW(sim::detect_bubbles(sim::GasField{}, kBed, 0, kW), std::invalid_argument);
  EXPECT_THROW(sim::detect_bubbles(bed(), kBed, 0, kW, 0), std::invalid_argument);
  EXPECT_THROW(sim::detect_bubbles(bed(), kBed, 0, 0), std::invalid_argument);
}

// --- Tracking ---

TEST(BubbleTracker, ARisingDiscIsOneTrackAtItsVelocity) {
  // 3.7 mm per 10 ms (0.37 m/s): not a whole number of cells, so the cells it covers change shape.
  sim::BubbleTracker tracker;
  const double u = 0.37, dt = 0.01;
  for (int n = 0; n < 16; ++n) {
    const auto& now =
        tracker.add(n * dt, bed_with_disc(0.0731, 0.1 + u * n * dt, 0.02), kBed, 0, kW);
    ASSERT_EQ(now.size(), 1u);
    EXPECT_EQ(now[0].bubble.track, 0);
  }
  const std::vector<sim::BubbleTrack> tracks = tracker.tracks();
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].points, 16);
  EXPECT_NEAR(tracks[0].rise_velocity, u, 0.01 * u);
  const sim::BubbleSummary s = tracker.summary();
  EXPECT_EQ(s.snapshots, 16);
  EXPECT_EQ(s.births, 1);
  EXPECT_EQ(s.merges + s.splits + s.eruptions + s.disappearances, 0);
  EXPECT_DOUBLE_EQ(s.bubbles_per_snapshot, 1.0);
  EXPECT_NEAR(s.rise_velocity_mean, u, 0.01 * u);
  EXPECT_TRUE(std::isnan(s.rise_velocity_sd));  // one track: no spread
  // The rise coefficient u / sqrt(g D_b) of the track's own mean diameter.
  EXPECT_NEAR(s.rise_coefficient_mean,
              tracks[0].rise_velocity / std::sqrt(9.81 * tracks[0].mean_diameter), 1e-12);
  EXPECT_NEAR(s.rise_coefficient_mean, u / std::sqrt(9.81 * 0.04),
              0.05 * u / std::sqrt(9.81 * 0.04));
  EXPECT_DOUBLE_EQ(s.bubbling_fraction, 1.0);
  EXPECT_NEAR(s.mean_diameter, 0.04, kCell);
}

// A bubble seen beside a slug rides with the slugging bed: it is counted apart and kept out of
// the diameters and the rise statistics (the default run's 2.9 m/s "bubble" with a rise
// coefficient of 6 was one); a read-back tracker keeps the flag.
TEST(BubbleTracker, BubblesOfSluggingSnapshotsAreCountedApart) {
  sim::BubbleTracker tracker;
  const double dt = 0.01;
  for (int n = 0; n < 8; ++n)  // a disc rising at 0.3 m/s in a bubbling bed
    tracker.add(n * dt, bed_with_disc(0.0731, 0.1 + 0.3 * n * dt, 0.02), kBed, 0, kW);
  for (int n = 8; n < 16; ++n) {  // then a second disc at 3 m/s beside a slug
    sim::GasField g = bed_with_disc(0.04, 0.05 + 3.0 * (n - 8) * dt, 0.012);
    rectangle(g, 0, 30, 60, 68);
    tracker.add(n * dt, g, kBed, 0, kW);
  }
  const sim::BubbleSummary s = tracker.summary();
  EXPECT_EQ(s.bubbles, 8);
  EXPECT_EQ(s.slug_observations, 8);
  EXPECT_EQ(s.slug_tracks, 1);
  EXPECT_EQ(s.rise_tracks, 1);
  EXPECT_NEAR(s.rise_velocity_mean, 0.3, 0.03);  // the bubbling one only
  EXPECT_NEAR(s.mean_diameter, 0.04, kCell);
  const sim::BubbleSummary back = sim::BubbleTracker::from_text(tracker.to_text()).summary();
  EXPECT_EQ(back.slug_observations, 8);
  EXPECT_EQ(back.rise_velocity_mean, s.rise_velocity_mean);
}

// The path a frame draws: every centroid of the bubbles seen in the last snapshot, oldest
// first; a track that ended is not drawn.
TEST(BubbleTracker, LivePathsHoldTheCurrentBubblesCentroids) {
  sim::BubbleTracker tracker;
  EXPECT_TRUE(sim::live_paths(tracker).empty());
  for (int n = 0; n < 4; ++n)
    tracker.add(0.01 * n, bed_with_disc(0.075, 0.1 + 0.004 * n, 0.02), kBed, 0, kW);
  std::vector<sim::BubblePath> paths = sim::live_paths(tracker);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0].track, 0);
  ASSERT_EQ(paths[0].z.size(), 4u);
  for (int n = 0; n < 4; ++n) EXPECT_NEAR(paths[0].z[n], 0.1 + 0.004 * n, kCell) << n;
  EXPECT_LT(paths[0].z[0], paths[0].z[3]);
  // The bubble gone (a dense bed): no path left to draw.
  tracker.add(0.04, bed(), kBed, 0, kW);
  EXPECT_TRUE(sim::live_paths(tracker).empty());
}

TEST(BubbleTracker, TwoDiscsThatMergeKeepTheLargerOnesTrack) {
  // A (r = 25 mm) and B (15 mm) close in by 5 mm each per snapshot; at the third they touch.
  sim::BubbleTracker tracker;
  int a_id = -1, b_id = -1;
  for (int n = 0; n < 3; ++n) {
    sim::GasField g = bed();
    disc(g, 0.045 + 0.005 * n, 0.2, 0.025);
    disc(g, 0.105 - 0.005 * n, 0.2, 0.015);
    const auto& now = tracker.add(0.01 * n, g, kBed, 0, kW);
    if (n < 2) {
      ASSERT_EQ(now.size(), 2u);
      const bool a_first = now[0].bubble.area > now[1].bubble.area;
      const int a = now[a_first ? 0 : 1].bubble.track, b = now[a_first ? 1 : 0].bubble.track;
      if (n == 0) a_id = a, b_id = b;
      EXPECT_EQ(a, a_id);
      EXPECT_EQ(b, b_id);
    } else {
      ASSERT_EQ(now.size(), 1u);  // merged
      EXPECT_EQ(now[0].bubble.track, a_id);
    }
  }
  ASSERT_NE(a_id, b_id);
  // The merged bubble goes on rising as A's.
  const auto& later = tracker.add(0.03, bed_with_disc(0.066, 0.205, 0.029), kBed, 0, kW);
  ASSERT_EQ(later.size(), 1u);
  EXPECT_EQ(later[0].bubble.track, a_id);
  const sim::BubbleSummary s = tracker.summary();
  EXPECT_EQ(s.merges, 1);
  EXPECT_EQ(s.births, 2);
  EXPECT_EQ(s.tracks, 2);
  EXPECT_EQ(s.splits + s.eruptions + s.disappearances, 0);
}

TEST(BubbleTracker, ADiscThatSplitsStartsOneNewTrack) {
  sim::BubbleTracker tracker;
  tracker.add(0, bed_with_disc(0.075, 0.2, 0.025), kBed, 0, kW);
  sim::GasField g = bed();
  disc(g, 0.055, 0.2, 0.015);  // 20 mm either side, two dense columns between them
  disc(g, 0.095, 0.2, 0.015);
  const auto& now = tracker.add(0.01, g, kBed, 0, kW);
  ASSERT_EQ(now.size(), 2u);
  EXPECT_NE(now[0].bubble.track, now[1].bubble.track);
  EXPECT_TRUE(now[0].bubble.track == 0 || now[1].bubble.track == 0);
  const sim::BubbleSummary s = tracker.summary();
  EXPECT_EQ(s.splits, 1);
  EXPECT_EQ(s.births, 1);
  EXPECT_EQ(s.merges, 0);
}

TEST(BubbleTracker, ADiscReachingTheSurfaceErupts) {
  // Rising 5 mm per snapshot from z = 0.33 m: closed off up to z = 0.375 m, open to the
  // freeboard at 0.38 m (its top cell then touches the first gas cell above the bed).
  sim::BubbleTracker tracker;
  for (int n = 0; n <= 10; ++n) {
    const double z = 0.33 + 0.005 * n;
    const auto& now = tracker.add(0.01 * n, bed_with_disc(0.075, z, 0.02), kBed, 0, kW);
    if (n <= 9)
      EXPECT_EQ(now.size(), 1u) << "z = " << z;
    else
      EXPECT_TRUE(now.empty()) << "z = " << z;
  }
  const sim::BubbleSummary s = tracker.summary();
  EXPECT_EQ(s.eruptions, 1);
  EXPECT_EQ(s.disappearances, 0);
  EXPECT_EQ(s.births, 1);
  EXPECT_EQ(s.tracks, 1);
  EXPECT_NEAR(s.rise_velocity_mean, 0.5, 0.005);
}

TEST(BubbleTracker, ADiscThatCollapsesDeepInTheBedDisappears) {
  sim::BubbleTracker tracker;
  tracker.add(0, bed_with_disc(0.075, 0.15, 0.02), kBed, 0, kW);
  tracker.add(0.01, bed(), kBed, 0, kW);
  const sim::BubbleSummary s = tracker.summary();
  EXPECT_EQ(s.disappearances, 1);
  EXPECT_EQ(s.eruptions, 0);
  EXPECT_DOUBLE_EQ(s.bubbling_fraction, 0.5);
}

TEST(BubbleTracker, ABubbleFarAwayIsANewOne) {
  // Further than 1.5 D_b from where the last one was: a birth, not the same bubble.
  sim::BubbleTracker tracker;
  tracker.add(0, bed_with_disc(0.075, 0.1, 0.01), kBed, 0, kW);
  const auto& now = tracker.add(0.01, bed_with_disc(0.075, 0.14, 0.01), kBed, 0, kW);
  ASSERT_EQ(now.size(), 1u);
  EXPECT_EQ(now[0].bubble.track, 1);
  EXPECT_EQ(tracker.summary().births, 2);
  EXPECT_EQ(tracker.summary().disappearances, 1);
}

TEST(BubbleTracker, ABubbleRisesOnlyOnceOffTheDistributor) {
  // A void grows on the distributor (its centroid climbs as it grows), then detaches and rises at
  // 0.5 m/s: one track, whose rise velocity is that of the detached bubble alone.
  sim::BubbleTracker tracker;
  for (int n = 0; n < 3; ++n)
    tracker.add(0.01 * n, bed_with_disc(0.075, 0, 0.012 + 0.004 * n), kBed, 0, kW);
  for (int n = 3; n < 8; ++n)
    tracker.add(0.01 * n, bed_with_disc(0.075, 0.03 + 0.005 * (n - 3), 0.02), kBed, 0, kW);
  const std::vector<sim::BubbleTrack> tracks = tracker.tracks();
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].points, 8);
  EXPECT_NEAR(tracks[0].rise_velocity, 0.5, 0.005);
  EXPECT_TRUE(tracker.records().front().bubble.distributor);
}

TEST(BubbleTracker, ALargeBubbleDoesNotHandItsTrackToASmallVoidFarAway) {
  // An 80 mm bubble leaves (here: erupts) and a one-cell void opens 0.1 m away: a new track.
  sim::BubbleTracker tracker;
  tracker.add(0, bed_with_disc(0.075, 0.3, 0.04), kBed, 0, kW);
  sim::GasField g = bed();
  disc(g, 0.075, 0.38, 0.04);  // open to the freeboard
  disc(g, 0.0775, 0.2025, 0.002);
  const auto& now = tracker.add(0.01, g, kBed, 0, kW);
  ASSERT_EQ(now.size(), 1u);
  EXPECT_EQ(now[0].bubble.track, 1);
  EXPECT_EQ(tracker.summary().eruptions, 1);
  EXPECT_EQ(tracker.summary().births, 2);
}

TEST(BubbleTracker, TrackIdsStartAtFirstTrack) {
  sim::BubbleTrackerSettings settings;
  settings.first_track = 7;  // a resumed run numbers on after the tracks it wrote
  sim::BubbleTracker tracker(settings);
  const auto& now = tracker.add(0, bed_with_disc(0.075, 0.2, 0.02), kBed, 0, kW);
  ASSERT_EQ(now.size(), 1u);
  EXPECT_EQ(now[0].bubble.track, 7);
}

TEST(BubbleTracker, ATrackerReadBackFromTextGoesOnExactly) {
  // The merge of TwoDiscsThatMerge..., saved after the first snapshot (a checkpoint) and read
  // back: the same tracks, events and text as a tracker that was never saved.
  const auto field = [](int n) {
    sim::GasField g = bed();
    disc(g, 0.045 + 0.005 * n, 0.2 + 0.0013 * n, 0.025);
    disc(g, 0.105 - 0.005 * n, 0.2, 0.015);
    return g;
  };
  sim::BubbleTracker whole, first;
  for (int n = 0; n < 4; ++n) whole.add(0.01 * n + 0.1, field(n), kBed, 0, kW);
  first.add(0.1, field(0), kBed, 0, kW);
  sim::BubbleTracker resumed = sim::BubbleTracker::from_text(first.to_text());
  for (int n = 1; n < 4; ++n) resumed.add(0.01 * n + 0.1, field(n), kBed, 0, kW);
  EXPECT_EQ(resumed.to_text(), whole.to_text());
  EXPECT_EQ(resumed.summary().merges, 1);
  EXPECT_DOUBLE_EQ(resumed.summary().rise_velocity_mean, whole.summary().rise_velocity_mean);
  EXPECT_THROW(sim::BubbleTracker::from_text("fluidbed-bubbles 1\nsettings"),
               std::invalid_argument);
}

TEST(BubbleTracker, SnapshotsMustComeInTimeOrder) {
  sim::BubbleTracker tracker;
  tracker.add(0.02, bed(), kBed, 0, kW);
  EXPECT_THROW(tracker.add(0.01, bed(), kBed, 0, kW), std::invalid_argument);
}

}  // namespace
