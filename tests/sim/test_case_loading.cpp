// Case files: defaults, the default case, derived numbers (model.md section 2), to_toml round trip,
// overrides, and a table of malformed or out-of-range cases with the message each must produce.
#include "sim/case.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <ostream>
#include <string>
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
  EXPECT_EQ(a.gas.density, b.gas.density);
  EXPECT_EQ(a.gas.viscosity, b.gas.viscosity);
  EXPECT_EQ(a.inlet.velocity, b.inlet.velocity);
  EXPECT_EQ(a.time.fidelity, b.time.fidelity);
  EXPECT_EQ(a.time.dt, b.time.dt);
  EXPECT_EQ(a.time.end, b.time.end);
  EXPECT_EQ(a.fill.packing_fraction, b.fill.packing_fraction);
  EXPECT_EQ(a.fill.max_time, b.fill.max_time);
  EXPECT_EQ(a.fill.rest_velocity, b.fill.rest_velocity);
  EXPECT_EQ(a.fill.max_velocity, b.fill.max_velocity);
  EXPECT_EQ(a.numerics.skin, b.numerics.skin);
  EXPECT_EQ(a.numerics.threads, b.numerics.threads);
  EXPECT_EQ(a.output.every, b.output.every);
  EXPECT_EQ(a.derived.dt, b.derived.dt);
  EXPECT_EQ(a.derived.stability_limit, b.derived.stability_limit);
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
  EXPECT_EQ(setup.time.fidelity, sim::Fidelity::seed);
  // The "same as particle-particle" markers are resolved once, at load.
  EXPECT_EQ(setup.contact.wall_restitution, 0.9);
  EXPECT_EQ(setup.contact.wall_friction, 0.3);
}

TEST(CaseLoading, DefaultCaseFileLoads) {
  const sim::Case setup = sim::load_case(kDefaultCase);
  EXPECT_EQ(setup.source, kDefaultCase.string());
  EXPECT_EQ(setup.column.angle_deg, 30.0);
  EXPECT_EQ(setup.time.end, 0.5);
  EXPECT_EQ(setup.output.every, 0.01);
  EXPECT_EQ(setup.time.fidelity, sim::Fidelity::seed);
  EXPECT_EQ(setup.inlet.velocity, 0.0);
  EXPECT_EQ(setup.contact.wall_restitution, setup.contact.restitution);
  EXPECT_EQ(setup.contact.wall_friction, setup.contact.friction);
  // Apart from the angle, end time and output interval it holds the struct defaults.
  sim::Case expected;
  expected.column.angle_deg = 30.0;
  expected.time.end = 0.5;
  expected.output.every = 0.01;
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

TEST(CaseLoading, CaseErrorJoinsProblemsOneALine) {
  const sim::CaseError error({"a.b: first", "c.d: second"});
  EXPECT_STREQ(error.what(), "a.b: first\nc.d: second");
  EXPECT_EQ(error.problems().size(), 2u);
}

// --- Derived numbers (model.md section 2) ---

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

  // The numbers quoted in model.md and the brief, to the digits they are quoted with
  // (a tolerance of half a unit in the last quoted digit, relative).
  expect_near_rel(d.particle_mass, 9.048e-5, 1e-4, "particle mass 9.048e-5 kg");
  expect_near_rel(d.contact_time_pp, 7.47e-4, 1e-3, "t_c p-p 7.47e-4 s");
  expect_near_rel(d.tsuji_dt, 2.11e-4, 3e-3, "Tsuji T/10 2.11e-4 s");
  expect_near_rel(d.stability_limit, 4.6e-4, 1e-2, "stability limit 4.6e-4 s");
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
        "fidelity \"seed\"", "steps per p-p contact", "margin", "N s/m", "kg m^2"}) {
    EXPECT_NE(report.find(expected), std::string::npos) << expected << " not in\n" << report;
  }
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
density = 1.1
viscosity = 1.7e-5
[time]
dt = 1.2345678901234567e-5
end = 1.5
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
)";
  const sim::Case first = sim::load_case_string(text);
  ASSERT_EQ(first.time.fidelity, sim::Fidelity::custom);
  const std::string written = sim::to_toml(first);
  for (const char* section : {"[column]", "[particles]", "[contact]", "[gas]", "[inlet]", "[time]",
                              "[fill]", "[numerics]", "[output]"}) {
    EXPECT_NE(written.find(section), std::string::npos) << section;
  }
  const sim::Case second = sim::load_case_string(written);
  expect_same_inputs(first, second);
  EXPECT_EQ(sim::to_toml(second), written);
}

TEST(CaseToToml, FidelityStepIsNotWrittenBack) {
  // A seed or resolved case writes dt = 0, so reading it back does not see a seed/dt conflict.
  for (const char* fidelity : {"seed", "resolved"}) {
    const sim::Case first =
        sim::load_case_string(std::string("[time]\nfidelity = \"") + fidelity + "\"\n");
    const std::string written = sim::to_toml(first);
    EXPECT_NE(written.find("dt = 0.0"), std::string::npos) << written;
    const sim::Case second = sim::load_case_string(written);
    expect_same_inputs(first, second);
  }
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
      {"NegativeDiameterNoCascade",
       "[particles]\ndiameter = -0.004\n",
       {},
       {"particles.diameter: must be > 0 m (got -0.004)"},
       1},
      {"Angle95",
       "[column]\nangle_deg = 95\n",
       {},
       {"column.angle_deg: must be in [0, 90] degrees from vertical (got 95)"},
       1},
      {"UnknownKeyWithHint",
       "[contact]\nstifness = 800.0\n",
       {},
       {"contact.stifness: unknown key; did you mean 'stiffness'?"},
       1},
      {"UnknownKeyWithoutHint",
       "[gas]\ntemperature = 300\n",
       {},
       {"gas.temperature: unknown key (known: density, viscosity)"},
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
       {"time.dt: 0.001 s is above the stability limit 4.6e-4 s of this contact law; use <=",
        "time.fidelity = \"resolved\""},
       1},
      {"SeedDtTooCoarseForStiffSpring",
       "[contact]\nstiffness = 1e6\n",
       {},
       {"time.fidelity: \"seed\" uses dt = 2e-4 s, above the stability limit"},
       1},
      {"CustomWithoutDt",
       "[time]\nfidelity = \"custom\"\n",
       {},
       {"time.dt: time.fidelity = \"custom\" needs time.dt > 0"},
       1},
      {"FidelityAndDtConflict",
       "[time]\nfidelity = \"seed\"\ndt = 1e-4\n",
       {},
       {"time.dt: conflicts with time.fidelity = \"seed\"", "(got 1e-4)"},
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
      {"InletVelocityNeedsGasSolver",
       "[inlet]\nvelocity = 4\n",
       {},
       {"inlet.velocity: the gas solver is not in this build yet; set 0 for a DEM-only run (got "
        "4)"},
       1},
      {"InletVelocityNegative",
       "[inlet]\nvelocity = -1.0\n",
       {},
       {"inlet.velocity: must be >= 0 m/s (got -1.0)"},
       1},
      {"CountZero", "[particles]\ncount = 0\n", {}, {"particles.count: must be >= 1 (got 0)"}, 1},
      {"CountTooLarge",
       "[particles]\ncount = 6000000\n",
       {},
       {"particles.count: must be <= 5000000 (got 6000000)"},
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
      {"SkinOutOfRange",
       "[numerics]\nskin = 2.0\n",
       {},
       {"numerics.skin: must be in [0.05, 1.0]"},
       1},
      {"NegativeThreads",
       "[numerics]\nthreads = -1\n",
       {},
       {"numerics.threads: must be >= 0; 0 means all available cores (got -1)"},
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
