// Case files written back and changed: the to_toml round trip, the fidelity presets, the warnings
// of settings that run but cost accuracy, and --set overrides.
#include "sim/case.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "tests/sim/case_test_support.h"

namespace {

using namespace case_test;

// --- to_toml round trip ---

TEST(CaseToToml, DefaultsRoundTrip) {
  const sim::Case first = sim::load_case_string("");
  const std::string text = sim::to_toml(first);
  const sim::Case second = sim::load_case_string(text);
  expect_same_inputs(first, second);
  EXPECT_EQ(sim::to_toml(second), text);
}

TEST(CaseToToml, EveryKeyAndAwkwardValuesRoundTrip) {
  const std::string text = R"(
[column]
width = 0.30000000000000004
depth = 0.0123456789012345678
height = 2
angle_deg = 17.5
[particles]
count = 12345
diameter = 3.3e-3
density = 2500.5
seed = 9007199254740993
tracer = "left_right"
[contact]
stiffness = 1234.5678
restitution = 0.77
friction = 0.1
poisson = 0.25
wall_restitution = 0.6
wall_friction = 0.05
tangential_damping = "normal"
clamp_normal = true
[gas]
model = "coupled"
density = 1.1
viscosity = 1.7e-5
cells = [30, 200]
drag = "gidaspow-smooth"
eps_floor = 0.35000000000000003
[inlet]
schedule = [[0, 4.5], [0.30000000000000004, 4.5], [0.30000000000000004, 3.3e-1], [1.5, 0]]
[time]
dt = 1.2345678901234567e-5
end = 1.5
gas_every = 3
[fill]
packing_fraction = 0.3
max_time = 4.25
rest_velocity = 0.02
max_velocity = 0.2
[numerics]
skin = 0.5
threads = 7
[output]
every = 0.005
frame_every = 0.030000000000000002
vtk_every = 0.1
resolution = [641, 359]
colour_by = "speed"
view = "column"
voidage_map = false
bubble_eps = 0.65
movie = false
movie_fps = 60
backend = "egl"
vtk_compression = "none"

[experiment]
angles = [0, 7.5, 45]
velocity = 3.25
warmup = 0.1
duration = 0.30000000000000004
sample_every = 0.01
seeds = 5
fluidize_velocity = 5
fluidize_time = 0.5
umf_levels = [5, 4, 3, 2.5, 1]
umf_hold = 0.4
umf_skip = 0.15
)";
  const sim::Case first = sim::load_case_string(text);
  ASSERT_EQ(first.experiment.angles, (std::vector<double>{0, 7.5, 45}));
  ASSERT_EQ(first.experiment.umf_levels.size(), 5u);
  ASSERT_EQ(first.experiment.seeds, 5);
  ASSERT_EQ(first.time.fidelity, sim::Fidelity::custom);
  ASSERT_EQ(first.output.frame_every, 0.030000000000000002);
  ASSERT_EQ(first.output.width, 641);
  ASSERT_EQ(first.output.vtk_compression, sim::VtkCompression::none);
  ASSERT_EQ(first.inlet.schedule.size(), 4u);
  ASSERT_EQ(first.gas.drag, sim::DragModel::gidaspow_smooth);
  const std::string written = sim::to_toml(first);
  EXPECT_NE(written.find("drag = \"gidaspow-smooth\""), std::string::npos) << written;
  EXPECT_NE(written.find("cells = [30, 200]"), std::string::npos) << written;
  EXPECT_NE(written.find("gas_every = 3"), std::string::npos) << written;
  for (const char* expected :
       {"frame_every = 0.030000000000000002", "vtk_every = 0.1", "resolution = [641, 359]",
        "colour_by = \"speed\"", "view = \"column\"", "voidage_map = false", "bubble_eps = 0.65",
        "movie = false", "movie_fps = 60", "backend = \"egl\"", "vtk_compression = \"none\""}) {
    EXPECT_NE(written.find(expected), std::string::npos) << expected << " not in\n" << written;
  }
  const std::string inlet =
      written.substr(written.find("[inlet]"), written.find("[time]") - written.find("[inlet]"));
  EXPECT_EQ(inlet.find("\nvelocity ="), std::string::npos) << "velocity beside a schedule\n"
                                                           << written;
  for (const char* expected : {"angles = [0.0, 7.5, 45.0]", "seeds = 5",
                               "umf_levels = [5.0, 4.0, 3.0, 2.5, 1.0]", "velocity = 3.25"}) {
    EXPECT_NE(written.find(expected), std::string::npos) << expected << " not in\n" << written;
  }
  for (const char* section : {"[column]", "[particles]", "[contact]", "[gas]", "[inlet]", "[time]",
                              "[fill]", "[numerics]", "[output]", "[experiment]"}) {
    EXPECT_NE(written.find(section), std::string::npos) << section;
  }
  const sim::Case second = sim::load_case_string(written);
  expect_same_inputs(first, second);
  EXPECT_EQ(sim::to_toml(second), written);
}

TEST(CaseToToml, DefaultCaseRoundTrips) {
  // Constant velocity, the coupled gas: velocity and an empty schedule are written.
  const sim::Case first = sim::load_case(kDefaultCase);
  const std::string written = sim::to_toml(first);
  for (const char* expected :
       {"model = \"coupled\"", "cells = [15, 200]", "cell_size = 0.0", "drag = \"seed\"",
        "eps_floor = 0.3", "velocity = 4.0", "schedule = []", "gas_every = 0"}) {
    EXPECT_NE(written.find(expected), std::string::npos) << expected << " not in\n" << written;
  }
  const sim::Case second = sim::load_case_string(written);
  expect_same_inputs(first, second);
  EXPECT_EQ(sim::to_toml(second), written);
}

TEST(CaseToToml, CellSizeIsWrittenAsTheCellsItChose) {
  // gas.cell_size is resolved into gas.cells at load; to_toml writes the cells and cell_size = 0
  // (both > 0 would conflict), so the grid, not the size, survives the round trip.
  const sim::Case first = sim::load_case_string("[gas]\nmodel = \"coupled\"\ncell_size = 0.007\n");
  const std::string written = sim::to_toml(first);
  EXPECT_NE(written.find("cells = [21, 143]"), std::string::npos) << written;
  EXPECT_NE(written.find("cell_size = 0.0"), std::string::npos) << written;
  const sim::Case second = sim::load_case_string(written);
  EXPECT_EQ(second.gas.cells_y, 21);
  EXPECT_EQ(second.gas.cells_z, 143);
  EXPECT_EQ(second.gas.cell_size, 0.0);
  EXPECT_EQ(second.derived.gas_cell_y, first.derived.gas_cell_y);
  EXPECT_EQ(second.derived.gas_cell_z, first.derived.gas_cell_z);
  EXPECT_EQ(sim::to_toml(second), written);
}

TEST(CaseToToml, FidelityStepIsNotWrittenBack) {
  // A seed or resolved case writes dt = 0, so reading it back does not see a seed/dt conflict.
  for (const char* fidelity : {"seed", "paper", "demo", "movie", "resolved"}) {
    const sim::Case first =
        sim::load_case_string(std::string("[time]\nfidelity = \"") + fidelity + "\"\n");
    const std::string written = sim::to_toml(first);
    EXPECT_NE(written.find("dt = 0.0"), std::string::npos) << written;
    const sim::Case second = sim::load_case_string(written);
    expect_same_inputs(first, second);
  }
}

// --- Fidelity presets (sim/fidelity.h) ---

// experiment.ladder_bed: relative to the case's folder like particles.from; an unset one is left
// out of the resolved text (the precision study hashes that text: adding the key must not change
// the hash of a case that does not use it); a set one round-trips.
TEST(CaseToToml, LadderBedIsTheCaseFoldersAndLeftOutWhenUnset) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fluidbed_ladder_bed";
  std::filesystem::create_directories(dir / "small");
  {
    std::ofstream(dir / "small" / "case.toml") << "[particles]\ncount = 200\n";
    std::ofstream(dir / "big.toml") << "[experiment]\nladder_bed = \"small/case.toml\"\n";
  }
  const sim::Case big = sim::load_case(dir / "big.toml");
  EXPECT_EQ(big.experiment.ladder_bed, (dir / "small" / "case.toml").lexically_normal().string());
  const std::string text = sim::to_toml(big);
  EXPECT_NE(text.find("ladder_bed = \"" + big.experiment.ladder_bed + "\""), std::string::npos);
  expect_same_inputs(big, sim::load_case_string(text));
  EXPECT_EQ(sim::to_toml(sim::load_case_string("")).find("ladder_bed"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(CaseRefusals, LadderBedMustBeACaseFileThatExists) {
  const auto named = [](const std::vector<std::string>& problems, const std::string& text) {
    return std::any_of(problems.begin(), problems.end(), [&](const std::string& p) {
      return p.find("experiment.ladder_bed") != std::string::npos &&
             p.find(text) != std::string::npos;
    });
  };
  EXPECT_TRUE(
      named(problems_of("[experiment]\nladder_bed = \"/no/such/case.toml\"\n"), "no such file"));
  EXPECT_TRUE(named(problems_of("[experiment]\nladder_bed = \"" +
                                kDefaultCase.parent_path().string() + "/README.md\"\n"),
                    "must be a case file (.toml)"));
  EXPECT_TRUE(
      problems_of("[experiment]\nladder_bed = \"" + kDefaultCase.string() + "\"\n").empty());
}

TEST(FidelityPresets, EachPresetSetsItsStepAndGasCadence) {
  // t_c = 7.475e-4 s for the default particles (CaseDerived above).
  struct Expect {
    const char* name;
    sim::Fidelity fidelity;
    double dt;
    int gas_every;
  };
  // movie's t_c/5 is held to omega_rot dt <= 1: Mindlin's k_t = 658.8 N/m gives omega_rot =
  // sqrt(6 k_t / (0.4 m)) = 1.045e4 rad/s, so dt = 9.57e-5 s (t_c/7.8); below, k_t = 2/7 k_n
  // (the paper's bed) leaves t_c/5.
  const double tc = 7.475e-4;
  const double omega_rot =
      std::sqrt(6 * 800.0 * 1.4 / 1.7 / (0.4 * 2700 * std::numbers::pi / 6 * 64e-9));
  for (const Expect& e : {Expect{"paper", sim::Fidelity::paper, 2.0e-4, 1},
                          Expect{"seed", sim::Fidelity::paper, 2.0e-4, 1},
                          Expect{"demo", sim::Fidelity::demo, tc / 4, 2},
                          Expect{"movie", sim::Fidelity::movie, 1 / omega_rot, 2},
                          Expect{"resolved", sim::Fidelity::resolved, tc / 20, 1}}) {
    const sim::Case c =
        sim::load_case_string(std::string("[time]\nfidelity = \"") + e.name + "\"\n");
    EXPECT_EQ(c.time.fidelity, e.fidelity) << e.name;
    EXPECT_NEAR(c.derived.dt, e.dt, 1e-3 * e.dt) << e.name;
    EXPECT_EQ(c.derived.gas_every, e.gas_every) << e.name;
    EXPECT_EQ(c.time.gas_every, 0) << e.name;  // not given: the preset's
  }
  const sim::Case matched = sim::load_case_string(
      "[contact]\ntangential_ratio = 0.2857142857142857\n[time]\nfidelity = \"movie\"\n");
  EXPECT_NEAR(matched.derived.dt, tc / 5, 1e-3 * tc / 5);
  EXPECT_NEAR(matched.derived.rotational_omega_dt, 0.92, 0.01);
  EXPECT_NEAR(1 / omega_rot, 9.57e-5, 0.01e-5);
  // A given time.gas_every wins over the preset's; custom without one steps the gas every step.
  EXPECT_EQ(
      sim::load_case_string("[time]\nfidelity = \"movie\"\ngas_every = 1\n").derived.gas_every, 1);
  EXPECT_EQ(sim::load_case_string("[time]\ndt = 1e-4\n").derived.gas_every, 1);
}

TEST(FidelityPresets, APresetsGasCadenceIsHeldToTheCflLimit) {
  // demo steps the gas every 2nd DEM step: at U = 10 m/s, dt_gas = 3.7e-4 s on 10 mm cells the
  // convection CFL is 10 / 0.3 x 3.7e-4 / 0.01 = 1.25; the refusal names the preset. (The second
  // problem: at 10 m/s the gas would press the bed on the lid by more than 0.2 d.)
  const std::vector<std::string> problems = problems_of(
      "[gas]\nmodel = \"coupled\"\n[inlet]\nvelocity = 10.0\n[time]\nfidelity = \"demo\"\n");
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[1].find("inlet.velocity: a bed the gas holds against the lid"),
            std::string::npos)
      << problems[1];
  EXPECT_NE(problems[0].find("time.gas_every: gas convection CFL 1.25 > 1"), std::string::npos)
      << problems[0];
  EXPECT_NE(problems[0].find("2 chosen by time.fidelity = \"demo\""), std::string::npos)
      << problems[0];
}

TEST(FidelityPresets, TangentialRatioReplacesMindlinsStiffness) {
  const sim::Case mindlin = sim::load_case_string("");
  const sim::Case matched = sim::load_case_string("[contact]\ntangential_ratio = 0.2857142857\n");
  EXPECT_NEAR(mindlin.derived.k_t, 800.0 * 2 * 0.7 / 1.7, 1e-9);
  EXPECT_NEAR(matched.derived.k_t, 800.0 * 2 / 7, 1e-6);
  // The rotational mode scales with sqrt(k_t): 2.09 x sqrt((2/7) / (1.4/1.7)) = 1.23.
  EXPECT_NEAR(matched.derived.rotational_omega_dt, 1.23, 0.01);
}

// --- Warnings: settings that run but cost accuracy ---

TEST(CaseWarnings, ThePapersStepLosesTheRotationalModeAndSaysSo) {
  // omega_rot dt = sqrt(2.5 Z k_t / m) dt = 2.09 at dt 2e-4 s (Z = 6, k_t = 658.8 N/m,
  // m = 9.048e-5 kg): beyond velocity Verlet's 2. The case still loads (the paper's settings stay
  // runnable), with one warning naming the measured consequence and the fix.
  const sim::Case seed = sim::load_case_string("");
  EXPECT_NEAR(seed.derived.rotational_omega_dt, 2.09, 0.01);
  ASSERT_EQ(seed.warnings.size(), 1u);
  EXPECT_NE(seed.warnings[0].find("rotational mode"), std::string::npos) << seed.warnings[0];
  EXPECT_NE(seed.warnings[0].find("packs 10% denser and 10% lower"), std::string::npos);
  EXPECT_NE(seed.warnings[0].find("time.dt <= 1.8e-4 s"), std::string::npos) << seed.warnings[0];
  // t_c/20 resolves it (omega_rot dt = 0.39): no warning.
  const sim::Case resolved = sim::load_case_string("[time]\nfidelity = \"resolved\"\n");
  EXPECT_LT(resolved.derived.rotational_omega_dt, 0.5);
  EXPECT_TRUE(resolved.warnings.empty());
  // Just below the limit: no warning; just above: the warning.
  const double limit = seed.derived.rotational_limit;
  const auto at = [](double dt) {
    return sim::load_case_string("[time]\ndt = " + std::to_string(dt) + "\n").warnings.size();
  };
  EXPECT_EQ(at(0.99 * limit), 0u);
  EXPECT_EQ(at(1.01 * limit), 1u);
}

TEST(CaseWarnings, AGasStepAboveTheMeasuredCflSaysSoAndAJetsPeakDoesNot) {
  // The paper's bed at U = 4 m/s on 10 mm cells: t_c/5 with a gas step every 3rd DEM step is a gas
  // step of 4.48e-4 s, CFL 4 / 0.3 x 4.48e-4 / 0.01 = 0.598 (blew up in 5 of 5 runs); every 2nd,
  // 0.40, ran. The first loads with a warning naming the largest gas_every under 0.55; the second
  // loads without one.
  const std::string bed =
      "[contact]\ntangential_ratio = 0.2857142857\n[gas]\nmodel = \"coupled\"\n[inlet]\n"
      "velocity = 4.0\n[time]\nfidelity = \"movie\"\n";
  const sim::Case every3 = sim::load_case_string(bed + "gas_every = 3\n");
  ASSERT_EQ(every3.warnings.size(), 1u);
  EXPECT_NE(every3.warnings[0].find("time.gas_every: gas convection CFL 0.598 at U = 4 m/s"),
            std::string::npos)
      << every3.warnings[0];
  EXPECT_NE(every3.warnings[0].find("use time.gas_every <= 2"), std::string::npos)
      << every3.warnings[0];
  EXPECT_TRUE(sim::load_case_string(bed).warnings.empty());  // movie's own: every 2nd
  // A brief 17 m/s jet over U = 2 m/s at t_c/10, gas every 2nd step (cases/bubble_injection):
  // its peak CFL 0.85 is refused above 1 only; the 2 m/s it sustains is CFL 0.10.
  const sim::Case jet = sim::load_case_string(
      "[gas]\nmodel = \"coupled\"\n[inlet]\nvelocity = 2.0\njets = [{ center = 0.075, width = "
      "0.01, velocity = 15.0, start = 0.3, duration = 0.04 }]\n[time]\ndt = 7.475e-5\n"
      "gas_every = 2\n");
  EXPECT_GT(jet.derived.gas_cfl, 0.55);
  EXPECT_TRUE(jet.warnings.empty()) << jet.warnings[0];
}

TEST(CaseWarnings, HertzKeysOnTheLinearLawAndTheSpringOnHertzAreSaidUnused) {
  const sim::Case linear = sim::load_case_string(
      "[contact]\nyoungs_modulus = 1e7\nreference_speed = 2.0\n[time]\nfidelity = "
      "\"resolved\"\n");
  ASSERT_EQ(linear.warnings.size(), 2u);
  EXPECT_NE(linear.warnings[0].find("contact.youngs_modulus: not used by contact.model = "
                                    "\"linear\""),
            std::string::npos)
      << linear.warnings[0];
  EXPECT_NE(linear.warnings[1].find("contact.reference_speed"), std::string::npos);
  const sim::Case hertz = sim::load_case_string(
      "[contact]\nmodel = \"hertz\"\nyoungs_modulus = 2.4e6\nstiffness = 900\n[time]\n"
      "fidelity = \"resolved\"\n");
  ASSERT_EQ(hertz.warnings.size(), 1u);
  EXPECT_NE(hertz.warnings[0].find("contact.stiffness: not used by contact.model = \"hertz\""),
            std::string::npos)
      << hertz.warnings[0];
}

TEST(CaseWarnings, AHertzBedTheGasPressesLightlyKeepsItsStep) {
  // The demo bed on Hertz at 4 m/s, which ran at the paper's dt (docs/precision/
  // stability_demo_hertz): the lid load stiffens the contacts by 2% over the reference impact's
  // (1328 against 1299 N/m), and the limit stays above that dt. At 6.4 m/s the pressed stiffness
  // is 1.44x and the limit falls below it (the refusal table).
  const std::string bed =
      "[column]\nwidth = 0.06\ndepth = 0.012\nheight = 0.6\nangle_deg = 30.0\n[particles]\n"
      "count = 3000\n[contact]\nmodel = \"hertz\"\nyoungs_modulus = 2.4e6\n[gas]\nmodel = "
      "\"coupled\"\ncells = [6, 60]\n[inlet]\nvelocity = ";
  const sim::Case light = sim::load_case_string(bed + "4.0\n");
  EXPECT_GT(light.derived.pressed_stiffness, 0.0);
  EXPECT_NEAR(light.derived.pressed_stiffness, 1.02 * light.derived.k_n, 0.01 * light.derived.k_n);
  EXPECT_GT(light.derived.stability_limit, 2e-4);
  EXPECT_NEAR(light.derived.stability_speed, 4.0, 1e-12);
  sim::Case pressed = light;
  pressed.inlet.velocity = 6.4;
  sim::derive(pressed);
  EXPECT_NEAR(pressed.derived.pressed_stiffness, 1.44 * pressed.derived.k_n,
              0.01 * pressed.derived.k_n);
  EXPECT_LT(pressed.derived.stability_limit, 1.8e-4);
}

TEST(CaseWarnings, HertzStepAboveTheRayleighCriterion) {
  // The paper's particles on E = 2.4e6 Pa (the linear law's t_c at 1 m/s): T_R = pi r
  // sqrt(rho/G) / (0.1631 nu + 0.8766) = 3.67e-4 s. The paper's dt 2e-4 s is 0.54 T_R: warned,
  // with 0.3 T_R = 1.1e-4 s; `resolved` (t_c/20 = 3.76e-5 s, 0.10 T_R) is not.
  const std::string hertz = "[contact]\nmodel = \"hertz\"\nyoungs_modulus = 2.4e6\n";
  const sim::Case paper = sim::load_case_string(hertz);
  EXPECT_NEAR(paper.derived.rayleigh_time, 3.67e-4, 0.01e-4);
  const auto rayleigh = [](const sim::Case& c) {
    return std::count_if(c.warnings.begin(), c.warnings.end(), [](const std::string& w) {
      return w.find("Rayleigh criterion") != std::string::npos;
    });
  };
  EXPECT_EQ(rayleigh(paper), 1);
  for (const std::string& w : paper.warnings) {
    if (w.find("Rayleigh") != std::string::npos) {
      EXPECT_NE(w.find("use time.dt <= 1.1e-4 s"), std::string::npos) << w;
    }
  }
  const sim::Case resolved = sim::load_case_string(hertz + "[time]\nfidelity = \"resolved\"\n");
  EXPECT_EQ(rayleigh(resolved), 0);
  EXPECT_NEAR(resolved.derived.contact_time_pp, 7.53e-4, 0.01e-4);
}

TEST(CaseWarnings, GasCflNumberOfTheDefaultCase) {
  // U_max = 4 m/s / eps_floor 0.3 x 2e-4 s / 10 mm = 0.267.
  const sim::Case setup = sim::load_case(kDefaultCase);
  EXPECT_DOUBLE_EQ(setup.derived.gas_cfl_velocity, 4.0);
  EXPECT_NEAR(setup.derived.gas_cfl, 4.0 / 0.3 * 2e-4 / 0.01, 1e-12);
}

// --- Overrides ---

TEST(CaseOverrides, NumberReplacesTheDefault) {
  const sim::Case setup = sim::load_case_string("", {"contact.stiffness=1000"});
  EXPECT_EQ(setup.contact.stiffness, 1000.0);
  EXPECT_NEAR(setup.derived.k_t, 1000 * 2 * 0.7 / 1.7, 1e-9);
}

TEST(CaseOverrides, ReplaceAFileValue) {
  const sim::Case setup =
      sim::load_case(kDefaultCase, {"column.angle_deg=10", "particles.count = 15000"});
  EXPECT_EQ(setup.column.angle_deg, 10.0);
  EXPECT_EQ(setup.particles.count, 15000);
}

TEST(CaseOverrides, BareWordIsAString) {
  const sim::Case setup = sim::load_case_string("", {"time.fidelity=resolved"});
  EXPECT_EQ(setup.time.fidelity, sim::Fidelity::resolved);
  EXPECT_DOUBLE_EQ(setup.derived.dt, setup.derived.contact_time_pp / 20);
}

TEST(CaseOverrides, QuotedStringAndBooleanValues) {
  const sim::Case setup =
      sim::load_case_string("", {"particles.tracer=\"none\"", "contact.clamp_normal=true",
                                 "contact.tangential_damping=normal", "time.dt=1e-5"});
  EXPECT_EQ(setup.particles.tracer, sim::TracerLayout::none);
  EXPECT_TRUE(setup.contact.clamp_normal);
  EXPECT_EQ(setup.contact.tangential_damping, sim::TangentialDamping::normal);
  EXPECT_EQ(setup.time.fidelity, sim::Fidelity::custom);
  EXPECT_EQ(setup.derived.dt, 1e-5);
}

TEST(CaseOverrides, GasInletAndTimeKeys) {
  const sim::Case setup = sim::load_case_string(
      "", {"gas.model=coupled", "gas.cells=[30, 100]", "gas.drag=gidaspow-smooth",
           "gas.eps_floor=0.4", "inlet.schedule=[[0, 4.5], [1, 2.5]]", "time.gas_every=2"});
  EXPECT_EQ(setup.gas.model, sim::GasModel::coupled);
  EXPECT_EQ(setup.gas.cells_y, 30);
  EXPECT_EQ(setup.gas.cells_z, 100);
  EXPECT_EQ(setup.gas.drag, sim::DragModel::gidaspow_smooth);  // a bare word with a hyphen
  EXPECT_EQ(setup.gas.eps_floor, 0.4);
  ASSERT_EQ(setup.inlet.schedule.size(), 2u);
  EXPECT_DOUBLE_EQ(sim::inlet_velocity(setup.inlet, 0.5), 3.5);
  EXPECT_EQ(setup.time.gas_every, 2);  // CFL 4.5 / 0.4 x 4e-4 s / 5 mm = 0.9
}

TEST(CaseOverrides, ChangeTheDefaultCaseGas) {
  const sim::Case faster =
      sim::load_case(kDefaultCase, {"inlet.velocity=4.5", "gas.cells=[30,200]"});
  EXPECT_EQ(faster.inlet.velocity, 4.5);
  EXPECT_EQ(faster.gas.cells_y, 30);
  EXPECT_EQ(faster.gas.cells_z, 200);
  // DEM only needs both the model and the velocity (the file's 4 m/s needs the coupled gas).
  const sim::Case dem = sim::load_case(kDefaultCase, {"gas.model=none", "inlet.velocity=0"});
  EXPECT_EQ(dem.gas.model, sim::GasModel::none);
  try {
    sim::load_case(kDefaultCase, {"gas.model=none"});
    FAIL() << "expected a CaseError";
  } catch (const sim::CaseError& error) {
    ASSERT_EQ(error.problems().size(), 1u) << error.what();
    EXPECT_EQ(error.problems()[0],
              "inlet.velocity: needs gas.model = \"coupled\" (got 4.0 with gas.model = \"none\")");
  }
}

TEST(CaseOverrides, OverridingAnAlternativeReplacesTheOtherFromTheFile) {
  // The default case gives gas.cells and inlet.velocity: a cell_size or schedule override replaces
  // them (a sweep puts a schedule on a case with a constant velocity), it is not a conflict.
  const sim::Case a = sim::load_case(kDefaultCase, {"gas.cell_size=0.005"});
  EXPECT_EQ(a.gas.cells_y, 30);
  EXPECT_EQ(a.gas.cells_z, 400);  // the 2 m column
  const sim::Case b = sim::load_case(kDefaultCase, {"inlet.schedule=[[0, 4.5], [2, 0]]"});
  ASSERT_EQ(b.inlet.schedule.size(), 2u);
  EXPECT_DOUBLE_EQ(sim::inlet_velocity(b.inlet, 1.0), 2.25);
  // Given both in one file is still a conflict (see the bad-input table).
}

TEST(CaseOverrides, OutputKeys) {
  // --set output.resolution=[640,360] is a TOML array; bare words are the choices.
  const sim::Case setup = sim::load_case(
      kDefaultCase, {"output.resolution=[640,360]", "output.colour_by=speed", "output.view=column",
                     "output.backend=egl", "output.vtk_compression=lz4", "output.movie=false",
                     "output.movie_fps=50", "output.frame_every=0.02", "output.vtk_every=0.05",
                     "output.bubble_eps=0", "output.voidage_map=false"});
  EXPECT_EQ(setup.output.width, 640);
  EXPECT_EQ(setup.output.height, 360);
  EXPECT_EQ(setup.output.colour_by, sim::ColourMode::speed);
  EXPECT_EQ(setup.output.view, sim::ViewMode::column);
  EXPECT_EQ(setup.output.backend, sim::RenderBackend::egl);
  EXPECT_EQ(setup.output.vtk_compression, sim::VtkCompression::lz4);
  EXPECT_FALSE(setup.output.movie);
  EXPECT_EQ(setup.output.movie_fps, 50);
  EXPECT_EQ(setup.output.frame_every, 0.02);
  EXPECT_EQ(setup.output.vtk_every, 0.05);
  EXPECT_EQ(setup.output.bubble_eps, 0.0);
  EXPECT_FALSE(setup.output.voidage_map);
  // With spaces, as a shell passes a quoted argument.
  const sim::Case spaced = sim::load_case_string("", {"output.resolution = [ 1920, 1080 ]"});
  EXPECT_EQ(spaced.output.width, 1920);
  EXPECT_EQ(spaced.output.height, 1080);
}

TEST(CaseOverrides, AValueThatIsNotOneTomlValueStaysAString) {
  // "1\nfoo = 2" would parse as two keys: it must become the string, not inject a key.
  const auto problems = problems_of("", {"particles.count=1\nfoo = 2"});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("particles.count: must be an integer (got \"1\\u000afoo = 2\")"),
            std::string::npos)
      << problems[0];
}

}  // namespace
