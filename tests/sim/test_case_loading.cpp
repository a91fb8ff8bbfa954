// Case files: defaults, the default case, the gas, inlet and output keys, inlet_velocity(), derived
// numbers (docs/model.md sections 2, 3 and 6), to_toml round trip, overrides, and a table of
// malformed or out-of-range cases with the message each must produce.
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

namespace {

const std::filesystem::path kDefaultCase =
    std::filesystem::path(FLUIDBED_SOURCE_DIR) / "cases" / "default" / "case.toml";

// Every problem of a case text that must fail to load (empty when it loads).
std::vector<std::string> problems_of(const std::string& text,
                                     const std::vector<std::string>& overrides = {}) {
  try {
    sim::load_case_string(text, overrides);
  } catch (const sim::CaseError& error) {
    return error.problems();
  }
  return {};
}

// Every field a case file can set; exact comparison (a round trip must not lose a bit).
void expect_same_inputs(const sim::Case& a, const sim::Case& b) {
  EXPECT_EQ(a.column.width, b.column.width);
  EXPECT_EQ(a.column.depth, b.column.depth);
  EXPECT_EQ(a.column.height, b.column.height);
  EXPECT_EQ(a.column.angle_deg, b.column.angle_deg);
  EXPECT_EQ(a.particles.count, b.particles.count);
  EXPECT_EQ(a.particles.diameter, b.particles.diameter);
  EXPECT_EQ(a.particles.density, b.particles.density);
  EXPECT_EQ(a.particles.seed, b.particles.seed);
  EXPECT_EQ(a.particles.tracer, b.particles.tracer);
  EXPECT_EQ(a.contact.stiffness, b.contact.stiffness);
  EXPECT_EQ(a.contact.restitution, b.contact.restitution);
  EXPECT_EQ(a.contact.friction, b.contact.friction);
  EXPECT_EQ(a.contact.poisson, b.contact.poisson);
  EXPECT_EQ(a.contact.wall_restitution, b.contact.wall_restitution);
  EXPECT_EQ(a.contact.wall_friction, b.contact.wall_friction);
  EXPECT_EQ(a.contact.tangential_damping, b.contact.tangential_damping);
  EXPECT_EQ(a.contact.clamp_normal, b.contact.clamp_normal);
  EXPECT_EQ(a.gas.model, b.gas.model);
  EXPECT_EQ(a.gas.density, b.gas.density);
  EXPECT_EQ(a.gas.viscosity, b.gas.viscosity);
  EXPECT_EQ(a.gas.cells_y, b.gas.cells_y);
  EXPECT_EQ(a.gas.cells_z, b.gas.cells_z);
  EXPECT_EQ(a.gas.cell_size, b.gas.cell_size);
  EXPECT_EQ(a.gas.drag, b.gas.drag);
  EXPECT_EQ(a.gas.eps_floor, b.gas.eps_floor);
  EXPECT_EQ(a.inlet.velocity, b.inlet.velocity);
  ASSERT_EQ(a.inlet.schedule.size(), b.inlet.schedule.size());
  for (std::size_t i = 0; i < a.inlet.schedule.size(); ++i) {
    EXPECT_EQ(a.inlet.schedule[i].t, b.inlet.schedule[i].t) << "schedule[" << i << "]";
    EXPECT_EQ(a.inlet.schedule[i].u, b.inlet.schedule[i].u) << "schedule[" << i << "]";
  }
  EXPECT_EQ(a.time.fidelity, b.time.fidelity);
  EXPECT_EQ(a.time.dt, b.time.dt);
  EXPECT_EQ(a.time.end, b.time.end);
  EXPECT_EQ(a.time.gas_every, b.time.gas_every);
  EXPECT_EQ(a.derived.gas_every, b.derived.gas_every);
  EXPECT_EQ(a.fill.packing_fraction, b.fill.packing_fraction);
  EXPECT_EQ(a.fill.max_time, b.fill.max_time);
  EXPECT_EQ(a.fill.rest_velocity, b.fill.rest_velocity);
  EXPECT_EQ(a.fill.max_velocity, b.fill.max_velocity);
  EXPECT_EQ(a.numerics.skin, b.numerics.skin);
  EXPECT_EQ(a.numerics.threads, b.numerics.threads);
  EXPECT_EQ(a.output.every, b.output.every);
  EXPECT_EQ(a.output.frame_every, b.output.frame_every);
  EXPECT_EQ(a.output.vtk_every, b.output.vtk_every);
  EXPECT_EQ(a.output.width, b.output.width);
  EXPECT_EQ(a.output.height, b.output.height);
  EXPECT_EQ(a.output.colour_by, b.output.colour_by);
  EXPECT_EQ(a.output.view, b.output.view);
  EXPECT_EQ(a.output.voidage_map, b.output.voidage_map);
  EXPECT_EQ(a.output.bubble_eps, b.output.bubble_eps);
  EXPECT_EQ(a.output.movie, b.output.movie);
  EXPECT_EQ(a.output.movie_fps, b.output.movie_fps);
  EXPECT_EQ(a.output.backend, b.output.backend);
  EXPECT_EQ(a.output.vtk_compression, b.output.vtk_compression);
  EXPECT_EQ(a.output.particle_format, b.output.particle_format);
  EXPECT_EQ(a.experiment.angles, b.experiment.angles);
  EXPECT_EQ(a.experiment.velocity, b.experiment.velocity);
  EXPECT_EQ(a.experiment.warmup, b.experiment.warmup);
  EXPECT_EQ(a.experiment.duration, b.experiment.duration);
  EXPECT_EQ(a.experiment.sample_every, b.experiment.sample_every);
  EXPECT_EQ(a.experiment.seeds, b.experiment.seeds);
  EXPECT_EQ(a.experiment.fluidize_velocity, b.experiment.fluidize_velocity);
  EXPECT_EQ(a.experiment.fluidize_time, b.experiment.fluidize_time);
  EXPECT_EQ(a.experiment.umf_levels, b.experiment.umf_levels);
  EXPECT_EQ(a.experiment.umf_hold, b.experiment.umf_hold);
  EXPECT_EQ(a.experiment.umf_skip, b.experiment.umf_skip);
  EXPECT_EQ(a.derived.dt, b.derived.dt);
  EXPECT_EQ(a.derived.stability_limit, b.derived.stability_limit);
  EXPECT_EQ(a.derived.gas_cell_y, b.derived.gas_cell_y);
  EXPECT_EQ(a.derived.gas_cell_z, b.derived.gas_cell_z);
  EXPECT_EQ(a.derived.umf_ergun, b.derived.umf_ergun);
  EXPECT_EQ(a.derived.terminal_velocity, b.derived.terminal_velocity);
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// Relative closeness, for numbers quoted to a few digits.
void expect_near_rel(double actual, double expected, double relative, const char* what) {
  EXPECT_NEAR(actual, expected, std::fabs(expected) * relative) << what;
}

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
  // Apart from the angle, end time, output intervals, the coupled gas and its velocity it holds the
  // struct defaults.
  sim::Case expected;
  expected.column.angle_deg = 30.0;
  expected.time.end = 0.5;
  expected.output.every = 0.01;
  expected.output.frame_every = 0.005;
  expected.output.vtk_every = 0.01;
  expected.output.vtk_compression = sim::VtkCompression::lz4;
  expected.gas.model = sim::GasModel::coupled;
  expected.inlet.velocity = 4.0;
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
  // The commented schedule in cases/default/case.toml, put in place of its velocity, loads.
  std::istringstream lines(read_text(kDefaultCase));
  std::string text;
  std::string example;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("velocity = ", 0) == 0) continue;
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
       {"Gas (docs/model.md section 3)", "coupled", "drag \"seed\"", "15 x 100", "mm", "2.5 d_p",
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
       {"model = \"coupled\"", "cells = [15, 100]", "cell_size = 0.0", "drag = \"seed\"",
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

TEST(FidelityPresets, EachPresetSetsItsStepAndGasCadence) {
  // t_c = 7.475e-4 s for the default particles (CaseDerived above).
  struct Expect {
    const char* name;
    sim::Fidelity fidelity;
    double dt;
    int gas_every;
  };
  const double tc = 7.475e-4;
  for (const Expect& e : {Expect{"paper", sim::Fidelity::paper, 2.0e-4, 1},
                          Expect{"seed", sim::Fidelity::paper, 2.0e-4, 1},
                          Expect{"demo", sim::Fidelity::demo, tc / 4, 2},
                          Expect{"movie", sim::Fidelity::movie, tc / 10, 3},
                          Expect{"resolved", sim::Fidelity::resolved, tc / 20, 1}}) {
    const sim::Case c =
        sim::load_case_string(std::string("[time]\nfidelity = \"") + e.name + "\"\n");
    EXPECT_EQ(c.time.fidelity, e.fidelity) << e.name;
    EXPECT_NEAR(c.derived.dt, e.dt, 1e-3 * e.dt) << e.name;
    EXPECT_EQ(c.derived.gas_every, e.gas_every) << e.name;
    EXPECT_EQ(c.time.gas_every, 0) << e.name;  // not given: the preset's
  }
  // A given time.gas_every wins over the preset's; custom without one steps the gas every step.
  EXPECT_EQ(
      sim::load_case_string("[time]\nfidelity = \"movie\"\ngas_every = 1\n").derived.gas_every, 1);
  EXPECT_EQ(sim::load_case_string("[time]\ndt = 1e-4\n").derived.gas_every, 1);
}

TEST(FidelityPresets, APresetsGasCadenceIsHeldToTheCflLimit) {
  // demo steps the gas every 2nd DEM step: at U = 10 m/s, dt_gas = 3.7e-4 s on 10 mm cells the
  // convection CFL is 10 / 0.3 x 3.7e-4 / 0.01 = 1.25; the refusal names the preset.
  const std::vector<std::string> problems = problems_of(
      "[gas]\nmodel = \"coupled\"\n[inlet]\nvelocity = 10.0\n[time]\nfidelity = \"demo\"\n");
  ASSERT_EQ(problems.size(), 1u);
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
  EXPECT_EQ(a.gas.cells_z, 200);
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

// --- Malformed and out-of-range cases ---

struct BadCase {
  const char* name;
  std::string text;
  std::vector<std::string> overrides;
  std::vector<std::string> expected;  // substrings, each in some problem
  int problem_count = -1;             // checked when >= 0 (catches cascades)
};

void PrintTo(const BadCase& bad, std::ostream* out) { *out << bad.name; }

std::vector<BadCase> bad_cases() {
  return {
      {"TomlSyntaxNamesLine",
       "[column]\nwidth = 0.15\ndepth = \n",
       {},
       {"case file: line 3, column"},
       1},
      {"UnclosedHeader", "\n\n[column\nwidth = 1\n", {}, {"case file: line 3, column"}, 1},
      {"WrongTypeInteger",
       "[particles]\ncount = \"abc\"\n",
       {},
       {"particles.count: must be an integer (got \"abc\")"},
       1},
      {"FloatForInteger",
       "[particles]\ncount = 2.5\n",
       {},
       {"particles.count: must be an integer (got 2.5)"},
       1},
      {"WrongTypeNumber",
       "[particles]\ndiameter = \"big\"\n",
       {},
       {"particles.diameter: must be a number (got \"big\")"},
       1},
      {"WrongTypeBoolean",
       "[contact]\nclamp_normal = 1\n",
       {},
       {"contact.clamp_normal: must be true or false (got 1)"},
       1},
      {"UnknownChoice",
       "[particles]\ntracer = \"diagonal\"\n",
       {},
       {"particles.tracer: must be one of \"lower_upper\", \"left_right\", \"none\" (got "
        "\"diagonal\")"},
       1},
      {"NotFinite",
       "[column]\nwidth = nan\n",
       {},
       {"column.width: must be a finite number (got nan)"},
       1},
      {"SectionNotATable", "column = 3\n", {}, {"column: must be a table"}, 1},
      {"ExperimentAngleOutOfRange",
       "[experiment]\nangles = [0, 30, 120]\n",
       {},
       {"experiment.angles[2]: must be a number in [0, 90] degrees (got 120)"},
       1},
      {"ExperimentAnglesNotAList",
       "[experiment]\nangles = 30\n",
       {},
       {"experiment.angles: must be an array of at least 1 number, each in [0, 90] degrees (got "
        "30)"},
       1},
      {"ExperimentTooFewUmfLevels",
       "[experiment]\numf_levels = [3, 2, 1]\n",
       {},
       {"experiment.umf_levels: must be an array of at least 4 numbers, each in [0, 100] m/s"},
       1},
      {"ExperimentNegativeUmfLevel",
       "[experiment]\numf_levels = [3, 2, 1, -1]\n",
       {},
       {"experiment.umf_levels[3]: must be a number in [0, 100] m/s (got -1)"},
       1},
      {"ExperimentHoldNotAboveSkip",
       "[experiment]\numf_hold = 0.2\numf_skip = 0.3\n",
       {},
       {"experiment.umf_hold: must be > experiment.umf_skip = 0.3 s"},
       1},
      {"ExperimentSampleEveryAboveHalfDuration",
       "[experiment]\nduration = 0.1\nsample_every = 0.08\n",
       {},
       {"experiment.sample_every: must be <= half of experiment.duration = 0.1 s"},
       1},
      {"ExperimentZeroVelocity",
       "[experiment]\nvelocity = 0\n",
       {},
       {"experiment.velocity: must be in (0, 100] m/s (got 0)"},
       1},
      {"ExperimentSeedsZero", "[experiment]\nseeds = 0\n", {}, {"experiment.seeds: must be"}, 1},
      {"NegativeDiameterNoCascade",
       "[particles]\ndiameter = -0.004\n",
       {},
       {"particles.diameter: must be > 0 m (got -0.004)"},
       1},
      {"EndTooFarForTheStepCount",
       "[time]\nend = 1.8e15\n",
       {},
       {"time.end: is 9e18 time steps of dt = 2e-4 s, more than 1e12", "use time.end <= 2e8 s"},
       1},
      {"GasEveryBreaksTheCflLimit",
       "[gas]\nmodel = \"coupled\"\n[inlet]\nvelocity = 4.0\n[time]\ngas_every = 10\n",
       {},
       {"time.gas_every: gas convection CFL 2.67 > 1", "use time.gas_every <= 3 (got 10)"},
       1},
      {"VelocityBreaksTheCflLimitAtEveryStep",
       "[gas]\nmodel = \"coupled\"\n[inlet]\nvelocity = 99.0\n",
       {},
       {"time.dt: gas convection CFL 6.6 > 1 (U_max 99 m/s",
        "lower the velocity, use larger gas cells or time.dt <= 3e-5 s"},
       1},
      {"CellSizeLargerThanTheColumn",
       "[gas]\nmodel = \"coupled\"\ncell_size = 0.5\n",
       {},
       {"gas.cell_size: is larger than the column (column.width = 0.15 m", "(got 0.5)"},
       1},
      {"StiffnessTooLargeToIntegrate",
       "[contact]\nstiffness = 1e308\n",
       {},
       {"contact.stiffness: gives a contact time of", "too short to integrate",
        "use a softer contact.stiffness"},
       1},
      {"ThreadsAboveTheLimit",
       "[numerics]\nthreads = 100000\n",
       {},
       {"numerics.threads: must be in 0..1024"},
       1},
      {"LongValueIsCutInTheMessage",
       "[particles]\ntracer = \"" + std::string(5000, 'x') + "\"\n",
       {},
       {"particles.tracer: must be one of", "(cut at 120 characters)"},
       1},
      {"Angle95",
       "[column]\nangle_deg = 95\n",
       {},
       {"column.angle_deg: must be in [0, 90] degrees (got 95)"},
       1},
      {"UnknownKeyWithHint",
       "[contact]\nstifness = 800.0\n",
       {},
       {"contact.stifness: unknown key; did you mean 'stiffness'?"},
       1},
      {"UnknownKeyWithoutHint",
       "[gas]\ntemperature = 300\n",
       {},
       {"gas.temperature: unknown key (known: model, density, viscosity, cells, cell_size, drag, "
        "eps_floor)"},
       1},
      {"UnknownSection",
       "[colum]\nwidth = 0.15\n",
       {},
       {"colum: unknown section; did you mean 'column'?"},
       1},
      {"RestitutionZero",
       "[contact]\nrestitution = 0\n",
       {},
       {"contact.restitution: must be in (0, 1]", "(got 0)"},
       1},
      {"RestitutionAboveOne",
       "[contact]\nrestitution = 1.2\n",
       {},
       {"contact.restitution: must be in (0, 1]"},
       1},
      {"PoissonHalf",
       "[contact]\npoisson = 0.5\n",
       {},
       {"contact.poisson: must be in [0, 0.5) (got 0.5)"},
       1},
      {"WallRestitutionZero",
       "[contact]\nwall_restitution = 0.0\n",
       {},
       {"contact.wall_restitution: must be in (0, 1], or < 0"},
       1},
      {"DtAboveStabilityLimit",
       "[time]\ndt = 0.001\n",
       {},
       {"time.dt: 0.001 s is above the stability limit 2.7e-4 s of this contact law in a packed "
        "bed; "
        "use <=",
        "time.fidelity = \"resolved\""},
       1},
      {"SeedDtTooCoarseForStiffSpring",
       "[contact]\nstiffness = 1e6\n",
       {},
       {"time.fidelity: \"paper\" uses dt = 2e-4 s, above the stability limit"},
       1},
      {"CustomWithoutDt",
       "[time]\nfidelity = \"custom\"\n",
       {},
       {"time.dt: time.fidelity = \"custom\" needs time.dt > 0"},
       1},
      {"FidelityAndDtConflict",
       "[time]\nfidelity = \"seed\"\ndt = 1e-4\n",
       {},
       {"time.dt: conflicts with time.fidelity = \"paper\"", "(got 1e-4)"},
       1},
      {"NegativeDt", "[time]\ndt = -1e-4\n", {}, {"time.dt: must be >= 0 s"}, 1},
      {"BedDoesNotFit",
       "[column]\nheight = 0.3\n",
       {},
       {"particles.count: the settled bed (solid fraction 0.60) would be 0.372 m high",
        "column.height = 0.3 m", "lower particles.count or raise column.height"},
       1},
      {"CloudTooDense",
       "[column]\nheight = 0.8\n",
       {},
       {"fill.packing_fraction: the poured cloud", "0.279", "particles.count", "column.height",
        "raise fill.packing_fraction"},
       1},
      {"DepthBelowOneDiameter",
       "[column]\ndepth = 0.003\n",
       {},
       {"column.depth: must be at least 1.0 particle diameter", "(got 0.003)"},
       -1},
      {"WidthBelowOneDiameter",
       "[column]\nwidth = 0.001\ndepth = 0.5\n",
       {},
       {"column.width: must be at least 1.0 particle diameter"},
       -1},
      {"InletVelocityNeedsCoupledGas",
       "[inlet]\nvelocity = 4\n",
       {},
       {"inlet.velocity: needs gas.model = \"coupled\" (got 4 with gas.model = \"none\")"},
       1},
      {"InletVelocityNeedsCoupledGasExplicitNone",
       "[gas]\nmodel = \"none\"\n",
       {"inlet.velocity=2.5"},
       {"inlet.velocity: needs gas.model = \"coupled\" (got 2.5 with gas.model = \"none\")"},
       1},
      {"InletScheduleNeedsCoupledGas",
       "[inlet]\nschedule = [[0, 4.5], [2, 0]]\n",
       {},
       {"inlet.schedule: needs gas.model = \"coupled\" (got 2 points with gas.model = \"none\")"},
       1},
      {"InletVelocityAbove100",
       "[gas]\nmodel = \"coupled\"\n[inlet]\nvelocity = 150\n",
       {},
       {"inlet.velocity: must be in [0, 100] m/s (got 150)"},
       1},
      {"VelocityAndScheduleBoth",
       "[gas]\nmodel = \"coupled\"\n[inlet]\nvelocity = 4.0\nschedule = [[0, 4.5]]\n",
       {},
       {"inlet.velocity: conflicts with inlet.schedule, which sets U(t); remove one of them (got "
        "4.0)"},
       1},
      {"ZeroVelocityAndScheduleBoth",
       "[gas]\nmodel = \"coupled\"\n[inlet]\nvelocity = 0\nschedule = [[0, 4.5]]\n",
       {},
       {"inlet.velocity: conflicts with inlet.schedule"},
       1},
      {"ScheduleDecreasingTime",
       "[gas]\nmodel = \"coupled\"\n[inlet]\nschedule = [[0, 4.0], [1.0, 3.0], [0.5, 2.0]]\n",
       {},
       {"inlet.schedule[2]: times must not decrease (got t = 0.5 after 1.0)"},
       1},
      {"ScheduleNegativeVelocity",
       "[gas]\nmodel = \"coupled\"\n[inlet]\nschedule = [[0, 4.0], [1, -1.0]]\n",
       {},
       {"inlet.schedule[1]: U must be in [0, 100] m/s (got U = -1.0)"},
       1},
      {"ScheduleVelocityAbove100",
       "[gas]\nmodel = \"coupled\"\n[inlet]\nschedule = [[0, 400]]\n",
       {},
       {"inlet.schedule[0]: U must be in [0, 100] m/s (got U = 400)"},
       1},
      {"ScheduleNegativeTime",
       "[gas]\nmodel = \"coupled\"\n[inlet]\nschedule = [[-1.0, 4.0], [1, 4.0]]\n",
       {},
       {"inlet.schedule[0]: t must be >= 0 s (got t = -1.0)"},
       1},
      {"ScheduleMalformedEntries",
       "[gas]\nmodel = \"coupled\"\n[inlet]\nschedule = [[0, 4.0], [1], [2, \"x\"], 3, [4, 1, "
       "2]]\n",
       {},
       {"inlet.schedule[1]: must be [t, U], two finite numbers (s, m/s) (got [1])",
        "inlet.schedule[2]: must be [t, U]", "(got [2, \"x\"])",
        "inlet.schedule[3]: must be [t, U]", "inlet.schedule[4]: must be [t, U]"},
       4},
      {"ScheduleNotFinite",
       "[gas]\nmodel = \"coupled\"\n[inlet]\nschedule = [[0, nan]]\n",
       {},
       {"inlet.schedule[0]: must be [t, U], two finite numbers"},
       1},
      {"ScheduleNotAnArray",
       "[gas]\nmodel = \"coupled\"\n[inlet]\nschedule = 4.5\n",
       {},
       {"inlet.schedule: must be an array of [t, U] points (s, m/s)", "(got 4.5)"},
       1},
      {"BadScheduleDoesNotCascade",
       "[inlet]\nvelocity = 2.0\nschedule = [[1, -2]]\n",
       {},
       {"inlet.schedule[0]: U must be in [0, 100] m/s", "inlet.velocity: needs gas.model"},
       2},
      {"CellsWrongShape",
       "[gas]\ncells = [15]\n",
       {},
       {"gas.cells: must be an array of two integers [ny, nz] (cells across W, along H) (got "
        "[15])"},
       1},
      {"CellsNotIntegers",
       "[gas]\ncells = [15.0, 100]\n",
       {},
       {"gas.cells: must be an array of two integers [ny, nz]", "(got [15.0, 100])"},
       1},
      {"CellsNotAnArray",
       "[gas]\ncells = 15\n",
       {},
       {"gas.cells: must be an array of two integers [ny, nz]", "(got 15)"},
       1},
      {"CellsThree",
       "[gas]\ncells = [15, 100, 2]\n",
       {},
       {"gas.cells: must be an array of two integers"},
       1},
      {"CellsZero", "[gas]\ncells = [0, 100]\n", {}, {"gas.cells: each must be in 1..2000"}, 1},
      {"CellsTooMany",
       "[gas]\ncells = [15, 3000]\n",
       {},
       {"gas.cells: each must be in 1..2000 (got [15, 3000])"},
       1},
      {"CellsOverrideWrongShape",
       "",
       {"gas.cells=[15, \"a\"]"},
       {"gas.cells: must be an array of two integers"},
       1},
      {"CellsSmallerThanAParticleAcrossW",
       "[gas]\nmodel = \"coupled\"\ncells = [50, 100]\n",
       {},
       {"gas.cells: a cell of 3.0 mm is smaller than a particle (4.0 mm); cells must be larger "
        "than "
        "a particle (docs/model.md section 3); use at most 37 cells across W (got [50, 100])"},
       1},
      {"CellsSmallerThanAParticleAlongH",
       "[gas]\nmodel = \"coupled\"\ncells = [15, 300]\n",
       {},
       {"gas.cells: a cell of 3.3 mm is smaller than a particle (4.0 mm)",
        "use at most 250 cells along H (got [15, 300])"},
       1},
      {"DefaultCellsSmallerThanAParticle",
       "[column]\nwidth = 0.05\nheight = 3.0\n[gas]\nmodel = \"coupled\"\n",
       {},
       {"gas.cells: a cell of 3.3 mm is smaller than a particle",
        "use at most 12 cells across W (got [15, 100], the default)"},
       1},
      {"CellSizeSmallerThanAParticle",
       "[gas]\nmodel = \"coupled\"\ncell_size = 0.003\n",
       {},
       {"gas.cell_size: a cell of 3.0 mm is smaller than a particle (4.0 mm); cells must be larger "
        "than a particle (docs/model.md section 3); use a gas.cell_size of at least 4.1 mm (got "
        "0.003)"},
       1},
      {"CellSizeOfOneDiameterRoundsBelowIt",
       "[gas]\nmodel = \"coupled\"\ncell_size = 0.004\n",
       {},
       {"gas.cell_size: a cell of 3.9 mm is smaller than a particle",
        "at least 4.1 mm (got 0.004)"},
       1},
      {"CellsAndCellSizeBoth",
       "[gas]\ncells = [15, 100]\ncell_size = 0.01\n",
       {},
       {"gas.cell_size: conflicts with gas.cells = [15, 100]; give one of them (gas.cell_size = 0 "
        "uses gas.cells) (got 0.01)"},
       1},
      {"CellSizeNegative",
       "[gas]\ncell_size = -0.01\n",
       {},
       {"gas.cell_size: must be >= 0 m; 0 uses gas.cells (got -0.01)"},
       1},
      {"CellSizeTooManyCells",
       "[gas]\ncell_size = 1e-4\n",
       {},
       {"gas.cell_size: gives 1500 x 10000 cells", "at most 2000 each way"},
       1},
      {"UnknownDragWithHint",
       "[gas]\ndrag = \"gidaspw\"\n",
       {},
       {"gas.drag: must be one of \"seed\", \"gidaspow\", \"gidaspow-smooth\" (got \"gidaspw\"); "
        "did you mean 'gidaspow'?"},
       1},
      {"DragWithUnderscore",
       "[gas]\ndrag = \"gidaspow_smooth\"\n",
       {},
       {"gas.drag: must be one of", "did you mean 'gidaspow-smooth'?"},
       1},
      {"DragNotAString", "[gas]\ndrag = 1\n", {}, {"gas.drag: must be one of", "(got 1)"}, 1},
      {"UnknownGasModelWithHint",
       "[gas]\nmodel = \"coupeld\"\n",
       {},
       {"gas.model: must be one of \"none\", \"coupled\" (got \"coupeld\"); did you mean "
        "'coupled'?"},
       1},
      {"UnknownGasModelDoesNotCascade",
       "[gas]\nmodel = \"on\"\ncells = [50, 100]\n[inlet]\nvelocity = 4.0\n",
       {},
       {"gas.model: must be one of"},
       1},
      {"UnknownGasKeyWithHint",
       "[gas]\ncell = [15, 100]\n",
       {},
       {"gas.cell: unknown key; did you mean 'cells'?"},
       1},
      {"UnknownInletKeyWithHint",
       "[inlet]\nschedul = []\n",
       {},
       {"inlet.schedul: unknown key; did you mean 'schedule'?"},
       1},
      {"EpsFloorTooLow",
       "[gas]\neps_floor = 0.01\n",
       {},
       {"gas.eps_floor: must be in [0.05, 0.9) (got 0.01)"},
       1},
      {"EpsFloorTooHigh",
       "[gas]\neps_floor = 0.9\n",
       {},
       {"gas.eps_floor: must be in [0.05, 0.9) (got 0.9)"},
       1},
      {"GasEveryNegative",
       "[time]\ngas_every = -1\n",
       {},
       {"time.gas_every: must be in 0..1000; 1 = a gas step every DEM step, 0 = chosen by "
        "time.fidelity (got -1)"},
       1},
      {"GasEveryNotAnInteger",
       "[time]\ngas_every = 2.5\n",
       {},
       {"time.gas_every: must be an integer (got 2.5)"},
       1},
      {"GasEveryTooLarge",
       "[time]\ngas_every = 5000\n",
       {},
       {"time.gas_every: must be in 0..1000; 1 = a gas step every DEM step"},
       1},
      {"InletVelocityNegative",
       "[inlet]\nvelocity = -1.0\n",
       {},
       {"inlet.velocity: must be in [0, 100] m/s (got -1.0)"},
       1},
      {"CountZero",
       "[particles]\ncount = 0\n",
       {},
       {"particles.count: must be in 1..5000000 (got 0)"},
       1},
      {"CountTooLarge",
       "[particles]\ncount = 6000000\n",
       {},
       {"particles.count: must be in 1..5000000 (got 6000000)"},
       1},
      {"ParticlesLighterThanGas",
       "[particles]\ndensity = 1.0\n",
       {},
       {"particles.density: must be greater than gas.density = 1.205 kg/m^3"},
       1},
      {"PackingFractionOutOfRange",
       "[fill]\npacking_fraction = 0.5\n",
       {},
       {"fill.packing_fraction: must be in [0.05, 0.35] (got 0.5)"},
       1},
      {"MaxVelocityBelowRest",
       "[fill]\nrest_velocity = 0.1\nmax_velocity = 0.05\n",
       {},
       {"fill.max_velocity: must be >= fill.rest_velocity = 0.1 m/s (got 0.05)"},
       1},
      {"OutputEveryAfterEnd",
       "[time]\nend = 0.01\n[output]\nevery = 0.1\n",
       {},
       {"output.every: must be <= time.end = 0.01 s (got 0.1)"},
       1},
      // --- output: rendering and export ---
      {"ViewHeightAboveTheColumn",
       "[column]\nheight = 0.6\n[particles]\ncount = 2000\n[output]\nview_height = 0.7\n",
       {},
       {"output.view_height: must be <= column.height = 0.6 m (0 draws the whole column) (got "
        "0.7)"},
       1},
      {"ViewHeightNegative",
       "[output]\nview_height = -0.1\n",
       {},
       {"output.view_height: must be >= 0 m; 0 = the whole column (got -0.1)"},
       1},
      {"FrameEveryNotANumber",
       "[output]\nframe_every = \"often\"\n",
       {},
       {"output.frame_every: must be a number (got \"often\")"},
       1},
      {"FrameEveryNegative",
       "[output]\nframe_every = -0.01\n",
       {},
       {"output.frame_every: must be >= 0 s; 0 = no frames (got -0.01)"},
       1},
      {"FrameEveryAfterEnd",
       "[time]\nend = 0.01\n[output]\nevery = 0.01\nframe_every = 0.1\n",
       {},
       {"output.frame_every: must be <= time.end = 0.01 s; 0 = none (got 0.1)"},
       1},
      {"FrameEveryBelowSeedDt",
       "[output]\nframe_every = 1e-4\n",
       {},
       {"output.frame_every: is shorter than the time step dt = 2e-4 s (time.fidelity = "
        "\"paper\"); "
        "raise output.frame_every to at least dt = 2e-4 s (or 0 for none) (got 1e-4)"},
       1},
      {"FrameEveryBelowResolvedDt",
       "[time]\nfidelity = \"resolved\"\n[output]\nframe_every = 1e-5\n",
       {},
       {"output.frame_every: is shorter than the time step dt = 3.74e-5 s (time.fidelity = "
        "\"resolved\"); raise output.frame_every to at least dt = 3.8e-5 s",
        "(got 1e-5)"},
       1},
      {"FrameEveryBelowDtByOverride",
       "",
       {"output.frame_every=5e-5"},
       {"output.frame_every: is shorter than the time step dt = 2e-4 s", "(got 5e-5)"},
       1},
      {"VtkEveryNotFinite",
       "[output]\nvtk_every = inf\n",
       {},
       {"output.vtk_every: must be a finite number (got inf)"},
       1},
      {"VtkEveryNegative",
       "[output]\nvtk_every = -1\n",
       {},
       {"output.vtk_every: must be >= 0 s; 0 = no ParaView files (got -1)"},
       1},
      {"VtkEveryAfterEnd",
       "[output]\nvtk_every = 0.75\n",
       {},
       {"output.vtk_every: must be <= time.end = 0.5 s; 0 = none (got 0.75)"},
       1},
      {"VtkEveryBelowCustomDt",
       "[time]\ndt = 1e-4\n[output]\nvtk_every = 5e-5\n",
       {},
       {"output.vtk_every: is shorter than the time step dt = 1e-4 s (time.dt); raise "
        "output.vtk_every to at least dt = 1e-4 s (or 0 for none) (got 5e-5)"},
       1},
      {"FrameAndVtkEveryBothBelowDt",
       "[output]\nframe_every = 1e-4\nvtk_every = 1e-4\n",
       {},
       {"output.frame_every: is shorter than", "output.vtk_every: is shorter than"},
       2},
      {"BadDtSkipsTheFrameRule",
       "[time]\ndt = -1\n[output]\nframe_every = 1e-6\n",
       {},
       {"time.dt: must be >= 0 s"},
       1},
      {"ResolutionOneNumber",
       "[output]\nresolution = [1280]\n",
       {},
       {"output.resolution: must be an array of two integers [width, height] in pixels, e.g. "
        "[1280, 720] (got [1280])"},
       1},
      {"ResolutionThreeNumbers",
       "[output]\nresolution = [1280, 720, 3]\n",
       {},
       {"output.resolution: must be an array of two integers [width, height] in pixels",
        "(got [1280, 720, 3])"},
       1},
      {"ResolutionFloats",
       "[output]\nresolution = [1280.0, 720]\n",
       {},
       {"output.resolution: must be an array of two integers", "(got [1280.0, 720])"},
       1},
      {"ResolutionNotAnArray",
       "[output]\nresolution = \"1280x720\"\n",
       {},
       {"output.resolution: must be an array of two integers", "(got \"1280x720\")"},
       1},
      {"ResolutionOverrideNotAnArray",
       "",
       {"output.resolution=640x360"},
       {"output.resolution: must be an array of two integers", "(got \"640x360\")"},
       1},
      {"ResolutionTooSmall",
       "[output]\nresolution = [8, 720]\n",
       {},
       {"output.resolution: each must be in 16..7680 pixels (got [8, 720])"},
       1},
      {"ResolutionTooLarge",
       "[output]\nresolution = [1280, 8000]\n",
       {},
       {"output.resolution: each must be in 16..7680 pixels (got [1280, 8000])"},
       1},
      {"ColourByUnknownWithHint",
       "[output]\ncolour_by = \"sped\"\n",
       {},
       {"output.colour_by: must be one of \"group\", \"speed\", \"vertical_velocity\" (got "
        "\"sped\"); did you mean 'speed'?"},
       1},
      {"ColourByWithHyphen",
       "[output]\ncolour_by = \"vertical-velocity\"\n",
       {},
       {"output.colour_by: must be one of", "did you mean 'vertical_velocity'?"},
       1},
      {"ColourByNotAString",
       "[output]\ncolour_by = 2\n",
       {},
       {"output.colour_by: must be one of", "(got 2)"},
       1},
      {"ColorBySpelledAmerican",
       "[output]\ncolor_by = \"speed\"\n",
       {},
       {"output.color_by: unknown key; did you mean 'colour_by'?"},
       1},
      {"ViewUnknownWithHint",
       "[output]\nview = \"colum\"\n",
       {},
       {"output.view: must be one of \"lab\", \"column\" (got \"colum\"); did you mean "
        "'column'?"},
       1},
      {"ViewUnknownWithoutHint",
       "[output]\nview = \"perspective\"\n",
       {},
       {"output.view: must be one of \"lab\", \"column\" (got \"perspective\")"},
       1},
      {"VoidageMapNotABoolean",
       "[output]\nvoidage_map = \"yes\"\n",
       {},
       {"output.voidage_map: must be true or false (got \"yes\")"},
       1},
      {"BubbleEpsOne",
       "[output]\nbubble_eps = 1.0\n",
       {},
       {"output.bubble_eps: must be in (0, 1), or 0 for no bubble outlines or tracking (got 1.0)"},
       1},
      {"BubbleEpsNegative",
       "[output]\nbubble_eps = -0.2\n",
       {},
       {"output.bubble_eps: must be in (0, 1), or 0 for no bubble outlines or tracking (got -0.2)"},
       1},
      {"BubbleEpsNotANumber",
       "[output]\nbubble_eps = true\n",
       {},
       {"output.bubble_eps: must be a number (got true)"},
       1},
      {"MovieNotABoolean",
       "[output]\nmovie = 1\n",
       {},
       {"output.movie: must be true or false (got 1)"},
       1},
      {"MovieFpsZero",
       "[output]\nmovie_fps = 0\n",
       {},
       {"output.movie_fps: must be in 1..120 (got 0)"},
       1},
      {"MovieFpsTooHigh",
       "[output]\nmovie_fps = 240\n",
       {},
       {"output.movie_fps: must be in 1..120 (got 240)"},
       1},
      {"MovieFpsNotAnInteger",
       "[output]\nmovie_fps = 29.97\n",
       {},
       {"output.movie_fps: must be an integer (got 29.97)"},
       1},
      {"BackendUnknownWithHint",
       "[output]\nbackend = \"osmsa\"\n",
       {},
       {"output.backend: must be one of \"osmesa\", \"egl\" (got \"osmsa\"); did you mean "
        "'osmesa'?"},
       1},
      {"BackendNotAString",
       "[output]\nbackend = [\"egl\"]\n",
       {},
       {"output.backend: must be one of", "(got [\"egl\"])"},
       1},
      {"VtkCompressionUnknownWithHint",
       "[output]\nvtk_compression = \"lz5\"\n",
       {},
       {"output.vtk_compression: must be one of \"zlib\", \"lz4\", \"none\" (got \"lz5\"); did "
        "you mean 'lz4'?"},
       1},
      {"VtkCompressionNotAString",
       "[output]\nvtk_compression = false\n",
       {},
       {"output.vtk_compression: must be one of", "(got false)"},
       1},
      {"UnknownOutputKeyWithHint",
       "[output]\nframe_evry = 0.01\n",
       {},
       {"output.frame_evry: unknown key; did you mean 'frame_every'?"},
       1},
      {"UnknownOutputKeyWithoutHint",
       "[output]\nformat = \"png\"\n",
       {},
       {"output.format: unknown key (known: every, ", "vtk_compression"},
       1},
      {"SeveralOutputProblemsAllReported",
       "[output]\nframe_every = -1\nresolution = [0, 0]\ncolour_by = \"rainbow\"\nmovie_fps = "
       "0\n",
       {"output.backend=glx", "output.bubble_eps=2"},
       {"output.frame_every: must be >= 0", "output.resolution: each must be in 16..7680 pixels",
        "output.colour_by", "output.movie_fps: must be in 1..120", "output.backend: must be one of",
        "output.bubble_eps: must be in (0, 1)"},
       6},
      {"SkinOutOfRange",
       "[numerics]\nskin = 2.0\n",
       {},
       {"numerics.skin: must be in [0.05, 1]"},
       1},
      {"NegativeThreads",
       "[numerics]\nthreads = -1\n",
       {},
       {"numerics.threads: must be in 0..1024; 0 means all available cores (got -1)"},
       1},
      {"EndTimeZero", "[time]\nend = 0\n", {}, {"time.end: must be > 0 s (got 0)"}, -1},
      {"OverrideWithoutEquals",
       "",
       {"contact.stiffness"},
       {"override \"contact.stiffness\": expected key.path=value"},
       1},
      {"OverrideEmptyKey", "", {"=5"}, {"override \"=5\": expected key.path=value"}, 1},
      {"OverrideEmptyKeyPart",
       "",
       {"contact..stiffness=5"},
       {"override \"contact..stiffness=5\": the key has an empty part"},
       1},
      {"OverrideBelowAValue",
       "[contact]\nstiffness = 800.0\n",
       {"contact.stiffness.x=1"},
       {"override \"contact.stiffness.x=1\": contact.stiffness is a value, not a section"},
       1},
      {"OverrideUnknownKey",
       "",
       {"contact.stifness=1000"},
       {"contact.stifness: unknown key; did you mean 'stiffness'?"},
       1},
      {"OverrideUnknownSection",
       "",
       {"colunm.width=0.2"},
       {"colunm: unknown section; did you mean 'column'?"},
       1},
      {"OverrideWrongType",
       "",
       {"particles.count=abc"},
       {"particles.count: must be an integer (got \"abc\")"},
       1},
      {"OverrideWithParseErrorStillReported",
       "[column\n",
       {"nokey"},
       {"case file: line 1", "override \"nokey\""},
       2},
      {"SeveralProblemsAllReported",
       "[particles]\ndiameter = -1.0\n[column]\nangle_deg = 95\n[contact]\nstifness = 1\n"
       "restitution = 0\n[colum]\n",
       {"time.fidelity=resolvd"},
       {"particles.diameter: must be > 0 m", "column.angle_deg: must be in [0, 90]",
        "contact.stifness: unknown key; did you mean 'stiffness'?", "contact.restitution",
        "colum: unknown section", "time.fidelity: must be one of"},
       6},
  };
}

class BadCaseTest : public testing::TestWithParam<BadCase> {};

TEST_P(BadCaseTest, ReportsTheProblem) {
  const BadCase& bad = GetParam();
  const std::vector<std::string> problems = problems_of(bad.text, bad.overrides);
  std::string all;
  for (const auto& problem : problems) all += "\n  " + problem;
  ASSERT_FALSE(problems.empty()) << bad.name << " loaded without a problem";
  for (const auto& expected : bad.expected) {
    const bool found = std::any_of(problems.begin(), problems.end(), [&](const std::string& p) {
      return p.find(expected) != std::string::npos;
    });
    EXPECT_TRUE(found) << "no problem contains: " << expected << "\nproblems:" << all;
  }
  if (bad.problem_count >= 0) {
    EXPECT_EQ(static_cast<int>(problems.size()), bad.problem_count) << "problems:" << all;
  }
  // Every problem reads "key.path: message" (or names the case file / override).
  for (const auto& problem : problems) EXPECT_NE(problem.find(": "), std::string::npos) << problem;
}

INSTANTIATE_TEST_SUITE_P(MalformedCases, BadCaseTest, testing::ValuesIn(bad_cases()),
                         [](const testing::TestParamInfo<BadCase>& param_info) {
                           return std::string(param_info.param.name);
                         });

TEST(CaseLoading, TableHasAtLeastTwentyBadCases) { EXPECT_GE(bad_cases().size(), 20u); }

}  // namespace
