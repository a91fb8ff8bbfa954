// Case files: defaults, the default case, the gas, inlet and output keys, inlet_velocity(), and the
// derived numbers (docs/model.md sections 2, 3 and 6). The to_toml round trip, presets, warnings
// and overrides: test_case_toml.cpp; malformed cases: test_case_refusals.cpp.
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

// --- Defaults and the default case ---

TEST(CaseLoading, EmptyTextGivesStructDefaults) {
  const sim::Case setup = sim::load_case_string("");
  sim::Case expected;
  sim::derive(expected);
  expected.source = "<string>";
  expect_same_inputs(setup, expected);
  EXPECT_EQ(setup.source, "<string>");
  EXPECT_EQ(setup.particles.count, 20000);
  EXPECT_EQ(setup.time.fidelity, sim::Fidelity::paper);
  EXPECT_EQ(setup.gas.model, sim::GasModel::none);
  EXPECT_EQ(setup.gas.cells_y, 15);
  EXPECT_EQ(setup.gas.cells_z, 100);
  EXPECT_EQ(setup.gas.drag, sim::DragModel::seed);
  EXPECT_TRUE(setup.inlet.schedule.empty());
  EXPECT_EQ(setup.time.gas_every, 0);     // chosen by the fidelity:
  EXPECT_EQ(setup.derived.gas_every, 1);  // the paper's, a gas step every DEM step
  // The "same as particle-particle" markers are resolved once, at load.
  EXPECT_EQ(setup.contact.wall_restitution, 0.9);
  EXPECT_EQ(setup.contact.wall_friction, 0.3);
  // Rendering and export: nothing is drawn or exported unless asked for.
  EXPECT_EQ(setup.output.frame_every, 0.0);
  EXPECT_EQ(setup.output.vtk_every, 0.0);
  EXPECT_EQ(setup.output.width, 1280);
  EXPECT_EQ(setup.output.height, 720);
  EXPECT_EQ(setup.output.colour_by, sim::ColourMode::group);
  EXPECT_EQ(setup.output.view, sim::ViewMode::lab);
  EXPECT_TRUE(setup.output.voidage_map);
  EXPECT_EQ(setup.output.bubble_eps, 0.8);
  EXPECT_TRUE(setup.output.movie);
  EXPECT_EQ(setup.output.movie_fps, 25);
  EXPECT_EQ(setup.output.backend, sim::RenderBackend::osmesa);
  EXPECT_EQ(setup.output.vtk_compression, sim::VtkCompression::zlib);
  EXPECT_EQ(setup.output.particle_format, sim::ParticleFormat::vtu);
}

TEST(CaseLoading, DefaultCaseFileLoads) {
  const sim::Case setup = sim::load_case(kDefaultCase);
  EXPECT_EQ(setup.source, kDefaultCase.string());
  EXPECT_EQ(setup.column.angle_deg, 30.0);
  EXPECT_EQ(setup.time.end, 0.5);
  EXPECT_EQ(setup.output.every, 0.01);
  EXPECT_EQ(setup.output.frame_every, 0.005);  // frames and ParaView files are on
  EXPECT_EQ(setup.output.vtk_every, 0.01);
  EXPECT_EQ(setup.time.fidelity, sim::Fidelity::paper);
  EXPECT_EQ(setup.gas.model, sim::GasModel::coupled);
  EXPECT_EQ(setup.inlet.velocity, 4.0);  // the paper's bubbling velocity
  EXPECT_TRUE(setup.inlet.schedule.empty());
  EXPECT_EQ(setup.contact.wall_restitution, setup.contact.restitution);
  EXPECT_EQ(setup.contact.wall_friction, setup.contact.friction);
  // Apart from the angle, end time, output intervals, the coupled gas and its velocity, the
  // precision study's ladder bed (cases/umf_quick) and the model study's choice of what the paper
  // leaves unstated (docs/model_study.md: a 2 m column with its 10 mm cells, k_t = 2/7 k_n, the
  // experiments' 1 s gas ramp; the experiments' pourings and times) it holds the struct defaults.
  sim::Case expected;
  expected.experiment.ladder_bed =
      (kDefaultCase.parent_path() / ".." / "umf_quick" / "case.toml").lexically_normal().string();
  expected.column.angle_deg = 30.0;
  expected.time.end = 0.5;
  expected.output.every = 0.01;
  expected.output.frame_every = 0.005;
  expected.output.vtk_every = 0.01;
  expected.output.vtk_compression = sim::VtkCompression::lz4;
  expected.gas.model = sim::GasModel::coupled;
  expected.inlet.velocity = 4.0;
  expected.column.height = 2.0;
  expected.gas.cells_z = 200;
  expected.contact.tangential_ratio = 2.0 / 7.0;
  expected.output.view_height = 1.0;
  expected.experiment.gas_ramp = 1.0;
  expected.experiment.warmup = 1.0;
  expected.experiment.duration = 8.0;
  expected.experiment.seeds = 5;
  expected.experiment.umf_seeds = 3;
  sim::derive(expected);
  expect_same_inputs(setup, expected);
}

TEST(CaseLoading, MissingFileNamesThePath) {
  const std::filesystem::path missing = std::filesystem::path(FLUIDBED_SOURCE_DIR) / "no-such.toml";
  try {
    sim::load_case(missing);
    FAIL() << "expected a CaseError";
  } catch (const sim::CaseError& error) {
    ASSERT_EQ(error.problems().size(), 1u);
    EXPECT_EQ(error.problems()[0], missing.string() + ": cannot open case file");
  }
}

TEST(CaseLoading, AFileThatNeverEndsIsRefusedNotRead) {
  // /dev/zero used to be read until memory ran out (std::bad_alloc).
  try {
    sim::load_case("/dev/zero");
    FAIL() << "expected a CaseError";
  } catch (const sim::CaseError& error) {
    ASSERT_EQ(error.problems().size(), 1u);
    EXPECT_NE(error.problems()[0].find("/dev/zero: not a regular file"), std::string::npos)
        << error.problems()[0];
  }
}

TEST(CaseLoading, CaseErrorJoinsProblemsOneALine) {
  const sim::CaseError error({"a.b: first", "c.d: second"});
  EXPECT_STREQ(error.what(), "a.b: first\nc.d: second");
  EXPECT_EQ(error.problems().size(), 2u);
}

// --- The gas, inlet and gas_every keys ---

TEST(CaseLoading, GasInletAndGasEveryKeysParse) {
  const sim::Case setup = sim::load_case_string(R"(
[gas]
model = "coupled"
density = 1.1
viscosity = 1.7e-5
cells = [20, 120]
cell_size = 0.0
drag = "gidaspow"
eps_floor = 0.35
[inlet]
velocity = 3.5
[time]
gas_every = 2
)");
  EXPECT_EQ(setup.gas.model, sim::GasModel::coupled);
  EXPECT_EQ(setup.gas.density, 1.1);
  EXPECT_EQ(setup.gas.viscosity, 1.7e-5);
  EXPECT_EQ(setup.gas.cells_y, 20);
  EXPECT_EQ(setup.gas.cells_z, 120);
  EXPECT_EQ(setup.gas.cell_size, 0.0);  // explicit 0 with explicit cells: no conflict
  EXPECT_EQ(setup.gas.drag, sim::DragModel::gidaspow);
  EXPECT_EQ(setup.gas.eps_floor, 0.35);
  EXPECT_EQ(setup.inlet.velocity, 3.5);
  EXPECT_TRUE(setup.inlet.schedule.empty());
  EXPECT_EQ(setup.time.gas_every, 2);  // CFL 3.5 / 0.35 x 4e-4 s / 7.5 mm = 0.53
  EXPECT_EQ(setup.derived.gas_cell_y, 0.15 / 20);
  EXPECT_EQ(setup.derived.gas_cell_z, 1.0 / 120);
}

TEST(CaseLoading, EveryDragNameParses) {
  const std::vector<std::pair<const char*, sim::DragModel>> names = {
      {"seed", sim::DragModel::seed},
      {"gidaspow", sim::DragModel::gidaspow},
      {"gidaspow-smooth", sim::DragModel::gidaspow_smooth}};
  for (const auto& [name, drag] : names) {
    const sim::Case setup = sim::load_case_string(std::string("[gas]\ndrag = \"") + name + "\"\n");
    EXPECT_EQ(setup.gas.drag, drag) << name;
    EXPECT_NE(sim::to_toml(setup).find(std::string("drag = \"") + name + "\""), std::string::npos)
        << name;
  }
}

TEST(CaseLoading, CellSizeChoosesTheGrid) {
  // 7 mm: W/size = 21.4 -> 21, H/size = 142.9 -> 143 (rounded to the nearest count).
  const sim::Case seven = sim::load_case_string("[gas]\ncell_size = 0.007\n");
  EXPECT_EQ(seven.gas.cell_size, 0.007);
  EXPECT_EQ(seven.gas.cells_y, 21);
  EXPECT_EQ(seven.gas.cells_z, 143);
  EXPECT_DOUBLE_EQ(seven.derived.gas_cell_y, 0.15 / 21);
  EXPECT_DOUBLE_EQ(seven.derived.gas_cell_z, 1.0 / 143);
  // 10 mm gives the default grid; a size near W leaves one cell across.
  const sim::Case ten = sim::load_case_string("[gas]\ncell_size = 0.01\nmodel = \"coupled\"\n");
  EXPECT_EQ(ten.gas.cells_y, 15);
  EXPECT_EQ(ten.gas.cells_z, 100);
  const sim::Case wide = sim::load_case_string("[gas]\ncell_size = 0.12\n");
  EXPECT_EQ(wide.gas.cells_y, 1);  // round(1.25)
  EXPECT_EQ(wide.gas.cells_z, 8);  // round(8.33)
  // derive() resolves the size of a hand-built case the same way.
  sim::Case hand;
  hand.gas.cell_size = 0.007;
  sim::derive(hand);
  EXPECT_EQ(hand.gas.cells_y, 21);
  EXPECT_EQ(hand.gas.cells_z, 143);
}

TEST(CaseLoading, ScheduleParses) {
  const sim::Case setup = sim::load_case_string(
      "[gas]\nmodel = \"coupled\"\n[inlet]\nschedule = [[0, 4.5], [2.0, 4.5], [2.0, 3], [5.5, "
      "0]]\n");
  ASSERT_EQ(setup.inlet.schedule.size(), 4u);
  EXPECT_EQ(setup.inlet.schedule[0].t, 0.0);  // integers are read as numbers
  EXPECT_EQ(setup.inlet.schedule[0].u, 4.5);
  EXPECT_EQ(setup.inlet.schedule[2].t, 2.0);
  EXPECT_EQ(setup.inlet.schedule[2].u, 3.0);
  EXPECT_EQ(setup.inlet.schedule[3].t, 5.5);
  EXPECT_EQ(setup.inlet.schedule[3].u, 0.0);
  EXPECT_EQ(setup.inlet.velocity, 0.0);
  // An empty schedule is a constant velocity, and may sit beside one.
  const sim::Case empty =
      sim::load_case_string("[gas]\nmodel = \"coupled\"\n[inlet]\nvelocity = 3.0\nschedule = []\n");
  EXPECT_TRUE(empty.inlet.schedule.empty());
  EXPECT_EQ(sim::inlet_velocity(empty.inlet, 1.0), 3.0);
  // A schedule that stays at 0 is still a schedule and needs nothing more than the coupled gas.
  EXPECT_NO_THROW(
      sim::load_case_string("[gas]\nmodel = \"coupled\"\n[inlet]\nschedule = [[0, 0]]\n"));
}

TEST(CaseLoading, DefaultCaseScheduleExampleLoads) {
  // The commented schedule in cases/default/case.toml, put in place of its velocity, loads (as a
  // string: without the case's folder, so without its relative experiment.ladder_bed).
  std::istringstream lines(read_text(kDefaultCase));
  std::string text;
  std::string example;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("velocity = ", 0) == 0 || line.rfind("ladder_bed = ", 0) == 0) continue;
    if (line.rfind("# schedule = ", 0) == 0) example = line.substr(2);
    text += line + "\n";
  }
  ASSERT_FALSE(example.empty()) << "no '# schedule = ' example in " << kDefaultCase;
  text.replace(text.find("[inlet]\n"), 8, "[inlet]\n" + example + "\n");
  const sim::Case setup = sim::load_case_string(text);
  ASSERT_GE(setup.inlet.schedule.size(), 2u);
  EXPECT_EQ(sim::inlet_velocity(setup.inlet, 0.0), 4.5);
  EXPECT_EQ(sim::inlet_velocity(setup.inlet, 1e6), 0.0);
}

// --- The output (rendering and export) keys ---

TEST(CaseLoading, OutputKeysParse) {
  const sim::Case setup = sim::load_case_string(R"(
[output]
every = 0.02
frame_every = 0.04
vtk_every = 0.1
resolution = [640, 360]
colour_by = "vertical_velocity"
view = "column"
voidage_map = false
bubble_eps = 0.7
movie = false
movie_fps = 30
backend = "egl"
vtk_compression = "lz4"
)");
  const sim::OutputConfig& output = setup.output;
  EXPECT_EQ(output.every, 0.02);
  EXPECT_EQ(output.frame_every, 0.04);
  EXPECT_EQ(output.vtk_every, 0.1);
  EXPECT_EQ(output.width, 640);
  EXPECT_EQ(output.height, 360);
  EXPECT_EQ(output.colour_by, sim::ColourMode::vertical_velocity);
  EXPECT_EQ(output.view, sim::ViewMode::column);
  EXPECT_FALSE(output.voidage_map);
  EXPECT_EQ(output.bubble_eps, 0.7);
  EXPECT_FALSE(output.movie);
  EXPECT_EQ(output.movie_fps, 30);
  EXPECT_EQ(output.backend, sim::RenderBackend::egl);
  EXPECT_EQ(output.vtk_compression, sim::VtkCompression::lz4);
}

TEST(CaseLoading, OutputLimitsThemselvesLoad) {
  // The ends of each range are allowed: integers for the intervals, 0 = off, one frame per step.
  const sim::Case low = sim::load_case_string(R"(
[output]
frame_every = 2e-4
vtk_every = 0
resolution = [16, 16]
bubble_eps = 0
movie_fps = 1
)");
  EXPECT_EQ(low.output.frame_every, 2e-4);  // = dt of fidelity "paper"
  EXPECT_EQ(low.output.width, 16);
  EXPECT_EQ(low.output.bubble_eps, 0.0);
  EXPECT_EQ(low.output.movie_fps, 1);
  const sim::Case high = sim::load_case_string(R"(
[time]
end = 2
[output]
frame_every = 2
vtk_every = 2
resolution = [7680, 7680]
bubble_eps = 0.999
movie_fps = 120
)");
  EXPECT_EQ(high.output.frame_every, 2.0);
  EXPECT_EQ(high.output.vtk_every, 2.0);
  EXPECT_EQ(high.output.height, 7680);
  EXPECT_EQ(high.output.movie_fps, 120);
}

TEST(CaseLoading, EveryOutputChoiceParsesAndIsWrittenBack) {
  // Each case-file name maps to its enum value, name_of() gives the name back, and to_toml writes
  // it so that it reads back the same.
  const auto check = [](const std::string& key, std::string_view name, auto value) {
    const std::string assignment = key + " = \"" + std::string(name) + "\"";
    const sim::Case setup = sim::load_case_string("[output]\n" + assignment + "\n");
    const std::string written = sim::to_toml(setup);
    EXPECT_NE(written.find(assignment), std::string::npos) << assignment << " not in\n" << written;
    EXPECT_EQ(sim::name_of(value), name);
    expect_same_inputs(setup, sim::load_case_string(written));
    return setup.output;
  };
  EXPECT_EQ(check("colour_by", "group", sim::ColourMode::group).colour_by, sim::ColourMode::group);
  EXPECT_EQ(check("colour_by", "speed", sim::ColourMode::speed).colour_by, sim::ColourMode::speed);
  EXPECT_EQ(check("colour_by", "vertical_velocity", sim::ColourMode::vertical_velocity).colour_by,
            sim::ColourMode::vertical_velocity);
  EXPECT_EQ(check("view", "lab", sim::ViewMode::lab).view, sim::ViewMode::lab);
  EXPECT_EQ(check("view", "column", sim::ViewMode::column).view, sim::ViewMode::column);
  EXPECT_EQ(check("backend", "osmesa", sim::RenderBackend::osmesa).backend,
            sim::RenderBackend::osmesa);
  EXPECT_EQ(check("backend", "egl", sim::RenderBackend::egl).backend, sim::RenderBackend::egl);
  EXPECT_EQ(check("vtk_compression", "none", sim::VtkCompression::none).vtk_compression,
            sim::VtkCompression::none);
  EXPECT_EQ(check("vtk_compression", "zlib", sim::VtkCompression::zlib).vtk_compression,
            sim::VtkCompression::zlib);
  EXPECT_EQ(check("vtk_compression", "lz4", sim::VtkCompression::lz4).vtk_compression,
            sim::VtkCompression::lz4);
  EXPECT_EQ(check("particle_format", "vtu", sim::ParticleFormat::vtu).particle_format,
            sim::ParticleFormat::vtu);
  EXPECT_EQ(check("particle_format", "vtp", sim::ParticleFormat::vtp).particle_format,
            sim::ParticleFormat::vtp);
}

// --- inlet_velocity ---

sim::InletConfig schedule_of(std::vector<sim::InletPoint> points) {
  sim::InletConfig inlet;
  inlet.velocity = 99;  // never used once a schedule is given
  inlet.schedule = std::move(points);
  return inlet;
}

TEST(CaseInletVelocity, ConstantWithoutASchedule) {
  sim::InletConfig inlet;
  inlet.velocity = 4.0;
  for (const double t : {-1.0, 0.0, 0.3, 1e9}) EXPECT_EQ(sim::inlet_velocity(inlet, t), 4.0) << t;
}

TEST(CaseInletVelocity, RampIsLinear) {
  const sim::InletConfig ramp = schedule_of({{1.0, 0.0}, {3.0, 4.0}});
  EXPECT_EQ(sim::inlet_velocity(ramp, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(sim::inlet_velocity(ramp, 1.5), 1.0);
  EXPECT_DOUBLE_EQ(sim::inlet_velocity(ramp, 2.0), 2.0);
  EXPECT_DOUBLE_EQ(sim::inlet_velocity(ramp, 2.75), 3.5);
  EXPECT_EQ(sim::inlet_velocity(ramp, 3.0), 4.0);
  // A ramp down through three points.
  const sim::InletConfig down = schedule_of({{0.0, 4.5}, {1.0, 2.5}, {3.0, 0.5}});
  EXPECT_DOUBLE_EQ(sim::inlet_velocity(down, 0.5), 3.5);
  EXPECT_DOUBLE_EQ(sim::inlet_velocity(down, 2.0), 1.5);
}

TEST(CaseInletVelocity, BeforeTheFirstAndAfterTheLastPointItHolds) {
  const sim::InletConfig inlet = schedule_of({{1.0, 2.0}, {3.0, 4.0}});
  EXPECT_EQ(sim::inlet_velocity(inlet, 0.0), 2.0);
  EXPECT_EQ(sim::inlet_velocity(inlet, -5.0), 2.0);
  EXPECT_EQ(sim::inlet_velocity(inlet, 3.0001), 4.0);
  EXPECT_EQ(sim::inlet_velocity(inlet, 1e9), 4.0);
  // One point: a constant.
  const sim::InletConfig single = schedule_of({{2.0, 1.5}});
  for (const double t : {0.0, 2.0, 7.0}) EXPECT_EQ(sim::inlet_velocity(single, t), 1.5) << t;
}

TEST(CaseInletVelocity, AStepTakesTheLaterValueAtItsTime) {
  // Two points at t = 5: 4.5 before, 4.0 at and after.
  const sim::InletConfig step = schedule_of({{0.0, 4.5}, {5.0, 4.5}, {5.0, 4.0}, {10.0, 4.0}});
  EXPECT_EQ(sim::inlet_velocity(step, 4.999), 4.5);
  EXPECT_EQ(sim::inlet_velocity(step, 5.0), 4.0);
  EXPECT_EQ(sim::inlet_velocity(step, 5.001), 4.0);
  // Three points at one time: the last one wins; a step at the very start too.
  const sim::InletConfig triple = schedule_of({{1.0, 1.0}, {1.0, 2.0}, {1.0, 3.0}, {2.0, 5.0}});
  EXPECT_EQ(sim::inlet_velocity(triple, 0.5), 1.0);
  EXPECT_EQ(sim::inlet_velocity(triple, 1.0), 3.0);
  EXPECT_DOUBLE_EQ(sim::inlet_velocity(triple, 1.5), 4.0);
  // A step followed by a ramp: the ramp starts from the later value.
  const sim::InletConfig step_ramp = schedule_of({{0.0, 0.0}, {0.0, 2.0}, {2.0, 4.0}});
  EXPECT_EQ(sim::inlet_velocity(step_ramp, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(sim::inlet_velocity(step_ramp, 1.0), 3.0);
}

// --- Derived numbers (docs/model.md section 2) ---

TEST(CaseDerived, DefaultsMatchTheQuotedNumbers) {
  const sim::Case setup = sim::load_case_string("");
  const sim::Derived& d = setup.derived;
  // Closed forms first, to 1e-12: these are the definitions, not approximations.
  const double volume = std::numbers::pi * 4.0e-3 * 4.0e-3 * 4.0e-3 / 6;
  EXPECT_NEAR(d.particle_volume, volume, volume * 1e-12);
  EXPECT_NEAR(d.particle_mass, 2700 * volume, 2700 * volume * 1e-12);
  EXPECT_NEAR(d.moment_of_inertia, 0.4 * d.particle_mass * 2e-3 * 2e-3,
              1e-12 * d.moment_of_inertia);
  EXPECT_EQ(d.reduced_mass_pp, d.particle_mass / 2);
  EXPECT_NEAR(d.k_t, 2 * 0.7 / 1.7 * 800, 1e-9);  // 0.824 k_n at nu = 0.3
  EXPECT_NEAR(d.eta_n_pp, 2 * d.zeta_pp * std::sqrt(d.reduced_mass_pp * 800), 1e-15);
  EXPECT_NEAR(d.eta_n_pw, 2 * d.zeta_pw * std::sqrt(d.particle_mass * 800), 1e-15);
  EXPECT_EQ(d.zeta_pp, d.zeta_pw);  // wall restitution defaults to the p-p one
  EXPECT_EQ(d.dt, 2.0e-4);          // seed fidelity

  // The numbers quoted in docs/model.md and the brief, to the digits they are quoted with
  // (a tolerance of half a unit in the last quoted digit, relative).
  expect_near_rel(d.particle_mass, 9.048e-5, 1e-4, "particle mass 9.048e-5 kg");
  expect_near_rel(d.contact_time_pp, 7.47e-4, 1e-3, "t_c p-p 7.47e-4 s");
  expect_near_rel(d.tsuji_dt, 2.11e-4, 3e-3, "Tsuji T/10 2.11e-4 s");
  expect_near_rel(d.stability_limit_pair, 4.6e-4, 1e-2, "pair stability limit 4.6e-4 s");
  // Packed bed: 2 (sqrt(1 + zeta^2) - zeta) / sqrt(6 k_n / m) = 2.656e-4 s.
  expect_near_rel(d.stability_limit, 2.656e-4, 1e-3, "packed-bed stability limit 2.656e-4 s");
  expect_near_rel(d.expected_bed_height, 0.372, 2e-3, "expected bed height 0.372 m");
  expect_near_rel(d.bed_weight_per_area, 5.9e3, 1e-2, "plateau 5.9 kPa");
  expect_near_rel(d.steps_per_contact, 3.7, 1.5e-2, "~3.7 steps per contact");
  // The wall contact is slower (mass m instead of m/2): sqrt(2) longer, and a looser limit.
  expect_near_rel(d.contact_time_pw, d.contact_time_pp * std::sqrt(2.0), 1e-12, "t_c p-w");
}

TEST(CaseDerived, DampingReproducesRestitutionWithTheReducedMass) {
  // e = exp(-pi zeta / sqrt(1 - zeta^2)) holds only if eta uses m* for p-p (m gives 0.861).
  const sim::Case setup = sim::load_case_string("");
  const sim::Derived& d = setup.derived;
  const double m_star = d.reduced_mass_pp;
  const double zeta_realised = d.eta_n_pp / (2 * std::sqrt(m_star * setup.contact.stiffness));
  const double e =
      std::exp(-std::numbers::pi * zeta_realised / std::sqrt(1 - zeta_realised * zeta_realised));
  EXPECT_NEAR(e, 0.9, 1e-12);
  // t_c is half the damped period: pi / (omega_n sqrt(1 - zeta^2)).
  const double omega_n = std::sqrt(setup.contact.stiffness / m_star);
  EXPECT_NEAR(d.contact_time_pp,
              std::numbers::pi / (omega_n * std::sqrt(1 - d.zeta_pp * d.zeta_pp)), 1e-15);
}

TEST(CaseDerived, FidelitiesChooseTheTimeStep) {
  const sim::Case resolved = sim::load_case_string("[time]\nfidelity = \"resolved\"\n");
  EXPECT_DOUBLE_EQ(resolved.derived.dt, resolved.derived.contact_time_pp / 20);
  EXPECT_DOUBLE_EQ(resolved.derived.steps_per_contact, 20.0);
  // A dt without a fidelity selects "custom".
  const sim::Case custom = sim::load_case_string("[time]\ndt = 1.0e-5\n");
  EXPECT_EQ(custom.time.fidelity, sim::Fidelity::custom);
  EXPECT_EQ(custom.derived.dt, 1.0e-5);
}

TEST(CaseDerived, PlateauScalesWithCosineOfAngle) {
  const sim::Case upright = sim::load_case_string("");
  const sim::Case tilted = sim::load_case(kDefaultCase);  // 30 degrees
  EXPECT_NEAR(tilted.derived.bed_weight_per_area,
              upright.derived.bed_weight_per_area * std::cos(std::numbers::pi / 6), 1e-9);
}

TEST(CaseDerived, WallRestitutionSetsWallDamping) {
  const sim::Case setup = sim::load_case_string("[contact]\nwall_restitution = 0.5\n");
  EXPECT_EQ(setup.contact.wall_restitution, 0.5);
  const double log_e = std::log(0.5);
  EXPECT_NEAR(setup.derived.zeta_pw,
              -log_e / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e), 1e-15);
  EXPECT_GT(setup.derived.zeta_pw, setup.derived.zeta_pp);
}

TEST(CaseDerived, DeriveResolvesWallMarkersOfAHandBuiltCase) {
  sim::Case setup;
  setup.contact.restitution = 0.8;
  setup.contact.friction = 0.4;
  sim::derive(setup);
  EXPECT_EQ(setup.contact.wall_restitution, 0.8);
  EXPECT_EQ(setup.contact.wall_friction, 0.4);
  EXPECT_EQ(setup.derived.zeta_pw, setup.derived.zeta_pp);
}

TEST(CaseDerived, DescribeDerivedShowsTheNumbersWithUnits) {
  const std::string report = sim::describe_derived(sim::load_case_string(""));
  for (const char* expected :
       {"9.048e-5", "kg", "7.475e-4", "2.113e-4", "4.599e-4", "0.3723", "5.915", "kPa",
        "fidelity \"paper\"", "steps per p-p contact", "margin", "N s/m", "kg m^2"}) {
    EXPECT_NE(report.find(expected), std::string::npos) << expected << " not in\n" << report;
  }
}

// --- Gas numbers (docs/model.md sections 3 and 6) ---

// Ergun's pressure drop per bed weight at minimum fluidization, minus 1 (0 at u_mf).
double ergun_residual(const sim::Case& c, double u, double g) {
  const double eps = 0.45;
  const double d = c.particles.diameter;
  const double mu = c.gas.viscosity;
  const double rho_g = c.gas.density;
  const double drop = 150 * mu * (1 - eps) * (1 - eps) * u / (eps * eps * eps * d * d) +
                      1.75 * rho_g * (1 - eps) * u * u / (eps * eps * eps * d);
  return drop / ((c.particles.density - rho_g) * g * (1 - eps)) - 1;
}

TEST(CaseDerived, GasNumbersMatchModelMd) {
  // docs/model.md section 6 quotes three significant digits: the tolerance is half a unit in the
  // last quoted digit (0.005 m/s for u_mf, 0.05 m/s for the terminal velocity).
  const sim::Case upright = sim::load_case_string("");
  const sim::Case tilted = sim::load_case(kDefaultCase);  // 30 degrees
  EXPECT_NEAR(upright.derived.umf_ergun, 2.05, 0.005) << "Ergun u_mf at eps_mf 0.45";
  EXPECT_NEAR(tilted.derived.umf_ergun, 2.05, 0.005) << "Ergun u_mf uses g, not g cos(theta)";
  EXPECT_NEAR(tilted.derived.umf_ergun_tilted, 1.90, 0.005) << "Ergun with g cos(30 deg)";
  EXPECT_EQ(upright.derived.umf_ergun_tilted, upright.derived.umf_ergun);  // cos(0) = 1
  EXPECT_NEAR(upright.derived.umf_wen_yu, 1.77, 0.005) << "Wen-Yu correlation";
  EXPECT_NEAR(upright.derived.terminal_velocity, 16.5, 0.05) << "terminal, C_D 0.43 (seed)";
  for (const char* drag : {"gidaspow", "gidaspow-smooth"}) {
    const sim::Case gidaspow =
        sim::load_case_string(std::string("[gas]\ndrag = \"") + drag + "\"\n");
    EXPECT_NEAR(gidaspow.derived.terminal_velocity, 16.3, 0.05) << "terminal, C_D 0.44, " << drag;
  }
  // The default grid: 10 mm cells, 2.5 particle diameters.
  EXPECT_DOUBLE_EQ(upright.derived.gas_cell_y, 0.01);
  EXPECT_DOUBLE_EQ(upright.derived.gas_cell_z, 0.01);
}

TEST(CaseDerived, ErgunRootsSatisfyTheBalance) {
  // The positive root of the quadratic, to rounding: residual below 1e-12 of the bed weight.
  for (const double angle : {0.0, 30.0, 60.0}) {
    sim::Case c;
    c.column.angle_deg = angle;
    sim::derive(c);
    const double g_tilted = 9.81 * std::cos(angle * std::numbers::pi / 180);
    EXPECT_NEAR(ergun_residual(c, c.derived.umf_ergun, 9.81), 0, 1e-12) << angle;
    EXPECT_NEAR(ergun_residual(c, c.derived.umf_ergun_tilted, g_tilted), 0, 1e-12) << angle;
    EXPECT_GT(c.derived.umf_ergun_tilted, 0) << angle;
  }
  // Wen-Yu from its definition: Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7.
  sim::Case c;
  sim::derive(c);
  const double ar = 1.205 * (2700 - 1.205) * 9.81 * std::pow(4e-3, 3) / (1.8e-5 * 1.8e-5);
  const double re_mf = std::sqrt(33.7 * 33.7 + 0.0408 * ar) - 33.7;
  EXPECT_NEAR(c.derived.umf_wen_yu, re_mf * 1.8e-5 / (1.205 * 4e-3), 1e-12);
}

TEST(CaseDerived, TerminalVelocityBalancesTheWeightInEveryRegime) {
  // Drag 0.5 C_D rho_g (pi d^2/4) U^2 against (rho_p - rho_g) V_p g, to 1e-9 of the weight, for a
  // Stokes-like particle (Re ~ 0.04), an intermediate one (Re ~ 50) and the default (Re ~ 4400).
  for (const double diameter : {2.0e-5, 3.0e-4, 4.0e-3}) {
    sim::Case c;
    c.particles.diameter = diameter;
    sim::derive(c);
    const double u = c.derived.terminal_velocity;
    const double re = 1.205 * u * diameter / 1.8e-5;
    const double cd = re <= 1000 ? 24 * (1 + 0.15 * std::pow(re, 0.687)) / re : 0.43;
    const double drag = 0.5 * cd * 1.205 * std::numbers::pi * diameter * diameter / 4 * u * u;
    const double weight =
        (2700 - 1.205) * std::numbers::pi * diameter * diameter * diameter / 6 * 9.81;
    EXPECT_NEAR(drag / weight, 1.0, 1e-9) << "d = " << diameter << ", Re = " << re;
  }
  // Above Re 1000 the closed form: U = sqrt(4 (rho_p - rho_g) g d / (3 C_D rho_g)).
  const sim::Case c = sim::load_case_string("");
  expect_near_rel(c.derived.terminal_velocity,
                  std::sqrt(4 * (2700 - 1.205) * 9.81 * 4e-3 / (3 * 0.43 * 1.205)), 1e-12,
                  "Newton-regime closed form");
}

TEST(CaseDerived, DescribeDerivedShowsTheGasBlock) {
  const std::string report = sim::describe_derived(sim::load_case(kDefaultCase));
  for (const char* expected :
       {"Gas (docs/model.md section 3)", "coupled", "drag \"seed\"", "15 x 200", "mm", "2.5 d_p",
        "2.053", "1.905", "g cos(30 deg)", "1.772", "16.51", "C_D 0.43", "m/s", "1.95 u_mf"}) {
    EXPECT_NE(report.find(expected), std::string::npos) << expected << " not in\n" << report;
  }
  EXPECT_EQ(report.find("gas.model = \"none\""), std::string::npos) << report;
  // DEM only: the block says so, and still lists the numbers.
  const std::string none = sim::describe_derived(sim::load_case_string(""));
  EXPECT_NE(none.find("gas.model = \"none\""), std::string::npos) << none;
  EXPECT_NE(none.find("2.053"), std::string::npos) << none;
  // A schedule is summarised by its range.
  const std::string swept = sim::describe_derived(sim::load_case_string(
      "[gas]\nmodel = \"coupled\"\ndrag = \"gidaspow\"\n[inlet]\nschedule = [[0, 4.5], [6, "
      "0]]\n"));
  EXPECT_NE(swept.find("0..4.5"), std::string::npos) << swept;
  EXPECT_NE(swept.find("schedule of 2 points"), std::string::npos) << swept;
  EXPECT_NE(swept.find("16.32"), std::string::npos) << swept;
}

}  // namespace
