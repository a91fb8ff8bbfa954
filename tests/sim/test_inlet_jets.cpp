// Orifices in the distributor (inlet.jets, docs/model.md section 3): the case key (read, written
// back exactly, refused with the key and the fix), the flux each face carries, continuity through
// the column, the jet's velocity peak above its orifice, and a pulse's open interval.
#include "sim/case.h"
#include "sim/fluid/boundaries.h"
#include "sim/gas_step.h"
#include "sim/particles/particles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

// The paper's 10 mm cells on a 0.15 x 0.5 m column; two jets: one two cells wide on the axis, one
// 12 mm wide straddling the faces at 0.03 m (0.025-0.037 m: 5 mm in cell 2, 7 mm in cell 3).
const char* kJetCase = R"(
[column]
width = 0.15
depth = 0.02
height = 0.5
[particles]
count = 100
[gas]
model = "coupled"
cells = [15, 50]
[inlet]
velocity = 1.0
jets = [{ center = 0.075, width = 0.02, velocity = 10.0 },
        { center = 0.031, width = 0.012, velocity = 4.0, start = 0.1, duration = 0.05 }]
[numerics]
threads = 1
)";

std::vector<std::string> problems_of(const std::string& jets, const std::string& extra = "") {
  try {
    std::vector<std::string> overrides = {"inlet.jets=" + jets};
    if (!extra.empty()) overrides.push_back(extra);
    sim::load_case_string(std::string(kJetCase), overrides);
  } catch (const sim::CaseError& e) {
    return e.problems();
  }
  return {};
}

bool any_contains(const std::vector<std::string>& problems, const std::string& text) {
  return std::any_of(problems.begin(), problems.end(),
                     [&](const std::string& p) { return p.find(text) != std::string::npos; });
}

}  // namespace

TEST(InletJets, ReadAndWrittenBackExactly) {
  const sim::Case c = sim::load_case_string(kJetCase);
  ASSERT_EQ(c.inlet.jets.size(), 2u);
  EXPECT_EQ(c.inlet.jets[1].center, 0.031);
  EXPECT_EQ(c.inlet.jets[1].start, 0.1);
  EXPECT_EQ(c.inlet.jets[0].duration, 0.0);  // default: stays open
  const sim::Case back = sim::load_case_string(sim::to_toml(c));
  ASSERT_EQ(back.inlet.jets.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.inlet.jets[i].center, c.inlet.jets[i].center);
    EXPECT_EQ(back.inlet.jets[i].width, c.inlet.jets[i].width);
    EXPECT_EQ(back.inlet.jets[i].velocity, c.inlet.jets[i].velocity);
    EXPECT_EQ(back.inlet.jets[i].start, c.inlet.jets[i].start);
    EXPECT_EQ(back.inlet.jets[i].duration, c.inlet.jets[i].duration);
  }
  // The CFL sees the fastest face: U + the axis jet (the two jets do not overlap).
  EXPECT_DOUBLE_EQ(c.derived.gas_cfl_velocity, 11.0);
}

TEST(InletJets, BadJetsAreRefusedWithTheKeyAndTheFix) {
  EXPECT_TRUE(any_contains(problems_of("[{ center = 0.145, width = 0.02, velocity = 5.0 }]"),
                           "inlet.jets[0]: the orifice [0.135, 0.155] m leaves the distributor"));
  EXPECT_TRUE(any_contains(problems_of("[{ center = 0.075, width = 0.004, velocity = 5.0 }]"),
                           "inlet.jets[0].width: 4.0 mm is narrower than a gas cell (10.0 mm"));
  EXPECT_TRUE(any_contains(problems_of("[{ center = 0.075, width = 0.02, speed = 5.0 }]"),
                           "inlet.jets[0].speed: unknown field"));
  EXPECT_TRUE(any_contains(problems_of("[{ center = 0.075, width = 0.02 }]"),
                           "inlet.jets[0].velocity: missing"));
  EXPECT_TRUE(any_contains(problems_of("[{ center = 0.075, width = 0.02, velocity = -1.0 }]"),
                           "inlet.jets[0].velocity: must be a number in [0, 100] m/s"));
  EXPECT_TRUE(any_contains(problems_of("[0.075, 0.02]"), "inlet.jets[0]: must be a table"));
  EXPECT_TRUE(any_contains(
      problems_of("[{ center = 0.075, width = 0.02, velocity = 5.0 }]", "gas.model=\"none\""),
      "inlet.jets: needs gas.model = \"coupled\""));
  EXPECT_TRUE(problems_of("[{ center = 0.14, width = 0.02, velocity = 5.0 }]").empty())
      << "an orifice flush with the wall is inside the distributor";
  // Through the depth: only the 3-D gas resolves it, inside [0, D], at least a cell.
  const std::string deep = "[{ center = 0.075, width = 0.02, velocity = 5.0, x_center = 0.01, ";
  EXPECT_TRUE(any_contains(problems_of(deep + "x_width = 0.01 }]"),
                           "inlet.jets[0].x_width: an orifice narrower than the depth needs the "
                           "3-D gas (gas.cells = [nx, ny, nz] with nx >= 2)"));
  const std::string three_d = "gas.cells=[2, 15, 50]";
  EXPECT_TRUE(problems_of(deep + "x_width = 0.01 }]", three_d).empty());
  EXPECT_TRUE(any_contains(problems_of(deep + "x_width = 0.03 }]", three_d),
                           "inlet.jets[0]: the orifice [-0.005, 0.025] m through the depth leaves "
                           "[0, 0.02] m (column.depth)"));
  EXPECT_TRUE(any_contains(problems_of(deep + "x_width = 0.005 }]", three_d),
                           "inlet.jets[0].x_width: 5.0 mm is narrower than a gas cell (10.0 mm "
                           "through D)"));
}

TEST(InletJets, ThroughPartOfTheDepthReadAndWrittenBack) {
  // x_center and x_width round-trip; a jet over the whole depth writes neither (old files read
  // the same).
  const sim::Case c = sim::load_case_string(
      std::string(kJetCase),
      {"gas.cells=[2, 15, 50]",
       "inlet.jets=[{ center = 0.075, width = 0.02, velocity = 5.0, x_center = 0.005, x_width = "
       "0.01 }, { center = 0.03, width = 0.02, velocity = 1.0 }]"});
  const std::string text = sim::to_toml(c);
  EXPECT_NE(text.find("x_center = 0.005, x_width = 0.01"), std::string::npos);
  EXPECT_NE(text.find("cells = [2, 15, 50]"), std::string::npos);
  const sim::Case back = sim::load_case_string(text);
  EXPECT_EQ(back.inlet.jets[0].x_center, 0.005);
  EXPECT_EQ(back.inlet.jets[0].x_width, 0.01);
  EXPECT_EQ(back.inlet.jets[1].x_width, 0.0);
  EXPECT_EQ(back.gas.cells_x, 2);
  EXPECT_EQ(sim::to_toml(sim::load_case_string(std::string(kJetCase))).find("x_width ="),
            std::string::npos);
}

TEST(InletJets, EachFaceCarriesItsShareAndTheTotalIsTheSum) {
  const sim::Case c = sim::load_case_string(kJetCase);
  sim::GasState gas = sim::make_gas(c);
  const double dy = gas.grid.dy, D = c.column.depth, W = c.column.width;
  for (double t : {0.0, 0.12}) {  // the pulse closed, then open
    sim::set_inlet_flux(gas, c.inlet.velocity, c.inlet.jets, t);
    double q = 0;
    for (double u : gas.inlet) q += u * dy * D;
    double expected = c.inlet.velocity * W * D;
    for (const sim::InletJet& jet : c.inlet.jets)
      if (sim::jet_open(jet, t)) expected += jet.velocity * jet.width * D;
    EXPECT_NEAR(q, expected, 1e-12 * expected) << "t = " << t;
  }
  // At t = 0.12 s: the axis jet fills cells 6 and 8 half and cell 7 whole (0.065-0.085 m); the
  // pulse puts 5/10 and 7/10 of 4 m/s on cells 2 and 3.
  EXPECT_NEAR(gas.inlet[7], 11.0, 1e-12);
  EXPECT_NEAR(gas.inlet[6], 6.0, 1e-12);
  EXPECT_NEAR(gas.inlet[2], 1.0 + 4.0 * 0.5, 1e-12);
  EXPECT_NEAR(gas.inlet[3], 1.0 + 4.0 * 0.7, 1e-12);
  EXPECT_EQ(gas.inlet[0], 1.0);
}

TEST(InletJets, PulseOpensAtStartForItsDuration) {
  const sim::InletJet pulse{0.075, 0.02, 10.0, 0.1, 0.05};
  EXPECT_FALSE(sim::jet_open(pulse, 0.0999));
  EXPECT_TRUE(sim::jet_open(pulse, 0.1));
  EXPECT_TRUE(sim::jet_open(pulse, 0.1499));
  EXPECT_FALSE(sim::jet_open(pulse, 0.1501));
  const sim::InletJet steady{0.075, 0.02, 10.0, 0.2, 0.0};
  EXPECT_FALSE(sim::jet_open(steady, 0.1));
  EXPECT_TRUE(sim::jet_open(steady, 1e6));
}

TEST(InletJets, GasLeavesAsItEntersAndRisesFastestAboveTheOrifice) {
  // An empty column (eps = 1): continuity makes the outlet flux equal the inlet's every step (the
  // pressure equation is solved exactly); the jet stays a faster stream above its orifice after
  // 0.1 m of rise (5 s of 2e-4 s steps would be needed to diffuse it away by the viscous-free
  // upwind scheme's numerical diffusion: its width grows ~sqrt(dz z)).
  const sim::Case c = sim::load_case_string(kJetCase);
  sim::GasState gas = sim::make_gas(c);
  sim::Particles none;
  const sim::GasGrid& g = gas.grid;
  const double dy = g.dy, D = c.column.depth;
  for (int s = 0; s < 500; ++s) {
    sim::set_inlet_flux(gas, c.inlet.velocity, c.inlet.jets, 0.0);
    sim::gas_step(gas, none, 2e-4, 1);
  }
  double in = 0, out = 0;
  for (int j = 0; j < g.ny; ++j) {
    in += gas.w[static_cast<std::size_t>(g.wface(j, 0))] * dy * D;
    out += gas.w[static_cast<std::size_t>(g.wface(j, g.nz))] * dy * D;
  }
  const double expected = (1.0 * 0.15 + 10.0 * 0.02) * D;
  EXPECT_NEAR(in, expected, 1e-12 * expected);
  EXPECT_NEAR(out, expected, 1e-9 * expected);
  const int k = 10;  // 0.1 m up
  const double axis = gas.w[static_cast<std::size_t>(g.wface(7, k))];
  const double wall = gas.w[static_cast<std::size_t>(g.wface(0, k))];
  std::printf("jet at 0.1 m: w = %.2f m/s on the axis, %.2f m/s at the wall\n", axis, wall);
  EXPECT_GT(axis, 2.0 * wall);
}
