// sim::step_many solves each gas step on one thread beside the next step's pair forces and adds
// its force before that step's gather: the same bits as one sim::step() after another, whatever
// the chunks, with the gas every step or every 2nd, with equal radii or not, across list rebuilds
// (which reorder the particles between a gas step's coupling in and its coupling out).
#include "sim/case.h"
#include "sim/step.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>
#include <string>

#include "tests/sim/state_differences.h"

namespace {

using test_support::differences;

// 4,500 particles (three pair blocks of 2,048: the thread that solves the gas takes blocks from
// the far end, the other from the front) in a 20-degree column, the gas at 2.6 m/s: it bubbles,
// so the list is rebuilt every few steps.
sim::Case bubbling_case(int gas_every) {
  return sim::load_case_string(R"(
[column]
width = 0.1
height = 0.5
angle_deg = 20.0
[particles]
count = 4500
[gas]
model = "coupled"
cells = [10, 50]
[inlet]
velocity = 2.6
[fill]
max_time = 0.05
[numerics]
threads = 2
)",
                               {"time.gas_every=" + std::to_string(gas_every)});
}

// unequal: radii 0.97-1.03 of the case's in turn (mass and inertia with them), so that the force
// on the particles needs each one's own radius in the order of its gas step's coupling in.
sim::State bubbling_bed(const sim::Case& setup, bool unequal = false) {
  sim::State s = sim::make_state(setup);
  sim::prepare_bed(s, setup);
  if (unequal) {
    sim::Particles& p = s.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double f = 0.97 + 0.02 * static_cast<double>(i % 4);
      p.radius[i] *= f;
      p.inv_mass[i] /= f * f * f;
      p.inv_inertia[i] /= f * f * f * f * f;
    }
    p.uniform_inv_mass = 0;
    sim::start(s);
  }
  sim::enable_gas(s, setup);
  for (int n = 0; n < 100; ++n) sim::step(s);
  return s;
}

void expect_same_bits(int gas_every, bool unequal = false) {
  const sim::Case setup = bubbling_case(gas_every);
  const sim::State start = bubbling_bed(setup, unequal);
  ASSERT_EQ(start.threads, 2) << "the beside path needs two threads";
  sim::State one_by_one = start;
  for (int n = 0; n < 240; ++n) sim::step(one_by_one);
  sim::State chunked = start;
  for (const std::int64_t m : {1, 2, 37, 100, 3, 97}) sim::step_many(chunked, m);
  const std::int64_t builds = one_by_one.neighbors.builds - start.neighbors.builds;
  EXPECT_GE(builds, 20) << "too few rebuilds to reorder the particles under a pending gas step";
  EXPECT_EQ(one_by_one.gas.stats.steps - start.gas.stats.steps, 240 / gas_every);
  EXPECT_EQ(chunked.gas.stats.steps, one_by_one.gas.stats.steps);
  EXPECT_EQ(chunked.gas.stats.pressure_drop, one_by_one.gas.stats.pressure_drop);
  EXPECT_EQ(chunked.gas.stats.drag_y, one_by_one.gas.stats.drag_y);
  EXPECT_EQ(differences(one_by_one, chunked), 0u) << "step_many went another way than step()";
}

TEST(GasBeside, StepManyIsStepAfterStepWithTheGasEveryStep) { expect_same_bits(1); }
TEST(GasBeside, StepManyIsStepAfterStepWithTheGasEverySecondStep) { expect_same_bits(2); }
TEST(GasBeside, StepManyIsStepAfterStepWithUnequalRadii) { expect_same_bits(1, true); }

}  // namespace
