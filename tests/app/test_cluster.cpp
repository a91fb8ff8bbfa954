// The unit scheduler in a world of one (app/cluster/units.h; across real ranks:
// tests/mpi/cluster_units_main.cpp) and the codecs its results travel in between ranks.
#include "app/studies/cluster/units.h"
#include "app/studies/cluster/world.h"
#include "app/studies/experiments/codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace {

TEST(ClusterUnits, AWorldOfOneRunsEveryUnitLongestFirstAndReturnsThemInOrder) {
  ASSERT_FALSE(app::cluster::active());
  app::cluster::UnitPlan plan;
  plan.count = 4;
  plan.cost = [](std::size_t k) { return k == 2 ? 10.0 : 1.0; };
  std::vector<std::size_t> ran, kept;
  const std::vector<int> got = app::cluster::run_units<int>(
      plan,
      [&](std::size_t k) {
        ran.push_back(k);
        return static_cast<int>(10 * k);
      },
      [&](std::size_t k, const int&) { kept.push_back(k); });
  EXPECT_EQ(got, (std::vector<int>{0, 10, 20, 30}));
  EXPECT_EQ(ran, (std::vector<std::size_t>{2, 0, 1, 3}));  // the costly one first, ties in order
  EXPECT_EQ(kept, ran);
}

TEST(ClusterUnits, AFailedUnitIsNamedOnceTheOthersHaveRun) {
  app::cluster::UnitPlan plan;
  plan.count = 3;
  plan.label = [](std::size_t k) { return "sweep " + std::to_string(k); };
  int ran = 0;
  try {
    app::cluster::run_units<int>(plan, [&](std::size_t k) {
      ++ran;
      if (k == 0) throw std::runtime_error("blew up at t = 0.3 s");
      return 1;
    });
    FAIL() << "expected the failed unit to be reported";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("1 of 3 units failed (the others finished)"), std::string::npos) << m;
    EXPECT_NE(m.find("sweep 0 (rank 0): blew up at t = 0.3 s"), std::string::npos) << m;
  }
  EXPECT_EQ(ran, 3);
}

// CBOR of the json form: the same bytes after a round trip means every member came back exact
// (NaN included, which json's == would call different).
template <class T>
nlohmann::json::binary_t::container_type bytes(const T& v) {
  return nlohmann::json::to_cbor(nlohmann::json(v));
}

TEST(ClusterCodec, AnAngleOfRunsAtTheBubblingVelocityComesBackBitForBit) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  app::FluidizedAngle a;
  a.angle_deg = 30;
  a.seeds = 2;
  a.side.ratio = 1.0 / 3.0;
  a.side.bubble_upper_share = nan;
  a.bubbles = 7;
  a.heights = {0.09, 0.49};
  a.profiles = {{sim::ProfileBin{0.005, {0.1, 0.01, -0.2, nan, 12}}}, {}};
  a.field = {sim::FieldCell{0.01, 0.02, {1e-300, 2, 3, 4, 5}}};
  a.gas_u = {std::nextafter(1.0, 2.0)};
  app::MixingSeries m;
  m.seed = 0xFFFFFFFFFFFFull;
  m.t = {0, 0.02};
  m.dm = {0.1, nan};
  a.mixing = {m};
  auto s = std::make_shared<sim::Snapshot>();
  s->time = 1.52;
  s->step = 7600;
  s->box = {0.015, 0.15, 1.0};
  s->gravity = {0, -4.9, -8.5};
  s->x = {0.001, 0.002};
  s->group = {0, 1};
  s->gas.ny = 1;
  s->gas.nz = 2;
  s->gas.eps = {0.4, 1.0};
  s->diagnostics.pressure_drop = 1459.25;
  s->diagnostics.list_builds = 42;
  s->bubble_paths = {sim::BubblePath{3, {0.07}, {0.2}}};
  a.pictures = {s};

  const app::FluidizedAngle b = nlohmann::json(a).get<app::FluidizedAngle>();
  EXPECT_EQ(bytes(b), bytes(a));
  ASSERT_EQ(b.pictures.size(), 1u);
  EXPECT_EQ(b.pictures[0]->gravity.y, -4.9);
  EXPECT_EQ(b.pictures[0]->diagnostics.list_builds, 42);
  EXPECT_EQ(b.pictures[0]->bubble_paths.at(0).track, 3);
  EXPECT_EQ(b.gas_u[0], std::nextafter(1.0, 2.0));
  EXPECT_TRUE(std::isnan(b.mixing[0].dm[1]));
}

TEST(ClusterCodec, AUmfSweepComesBackBitForBit) {
  app::UmfAngle a;
  a.angle_deg = 10;
  app::UmfLevel level;
  level.u = 2.25;
  level.dp = 1234.5678901234567;
  level.lid_supported = true;
  a.levels = {level, level};
  a.fit.umf = 1.89;
  a.fit.break_index = 5;
  a.fit.levels = {sim::PressureLevel{0.25, 100, 3}};
  a.fit.split_cost = {std::numeric_limits<double>::quiet_NaN(), 2.5};
  a.fit_first_half.umf = 1.8;
  a.umf_uncertainty = 0.09;
  a.settled = true;
  const app::UmfAngle b = nlohmann::json(a).get<app::UmfAngle>();
  EXPECT_EQ(bytes(b), bytes(a));
  EXPECT_EQ(b.levels[1].dp, 1234.5678901234567);
  EXPECT_TRUE(b.levels[0].lid_supported);
  EXPECT_EQ(b.fit.break_index, 5u);
}

}  // namespace
