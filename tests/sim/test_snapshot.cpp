// Snapshots: a copy in particle-id order that does not change when the state moves on.
#include "sim/snapshot.h"
#include "sim/step.h"

#include <gtest/gtest.h>

namespace {

TEST(Snapshot, HoldsParticlesInIdOrderAndStaysFixed) {
  sim::Case setup;
  setup.particles.count = 400;
  setup.column.height = 0.2;
  setup.numerics.threads = 1;
  sim::derive(setup);
  sim::State s = sim::make_state(setup);
  sim::pour(s, setup);
  for (int k = 0; k < 300; ++k) sim::step(s);  // falls: the list rebuilds and reorders
  ASSERT_GT(s.neighbors.builds, 1);
  const auto snap = sim::take_snapshot(s);
  ASSERT_EQ(snap->size(), 400u);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const auto id = static_cast<std::size_t>(s.particles.id[i]);
    EXPECT_EQ(snap->x[id], s.particles.x[i]);
    EXPECT_EQ(snap->vz[id], s.particles.vz[i]);
    EXPECT_EQ(snap->group[id], s.particles.group[i]);
  }
  EXPECT_EQ(snap->time, s.time);
  EXPECT_EQ(snap->diagnostics.step, s.step);
  const double z0 = snap->z[0];
  for (int k = 0; k < 50; ++k) sim::step(s);
  EXPECT_EQ(snap->z[0], z0);  // the snapshot is a copy, not a view
}

}  // namespace
