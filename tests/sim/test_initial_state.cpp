// A bed from a file: a CSV of particles or a checkpoint starts a run in place of the pour, and
// every bad row is reported with its row number and the fix.
#include "sim/case.h"
#include "sim/checkpoint.h"
#include "sim/initial_state.h"
#include "sim/step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

sim::Case small_case(int count = 400) {
  return sim::load_case_string("[column]\nwidth = 0.04\nheight = 0.2\n[particles]\ncount = " +
                                   std::to_string(count) + "\n[fill]\nmax_time = 0.6\n",
                               {"numerics.threads=1"});
}

// One folder per test process: ctest runs the tests of this file side by side.
fs::path temp_file(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("fluidbed_initial_state_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

const char* kHeader = "id,group,x,y,z,vx,vy,vz,wx,wy,wz,radius\n";

void write_csv(const fs::path& file, const sim::Particles& p) {
  std::ofstream out(file);
  out << kHeader;
  char line[512];
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::snprintf(line, sizeof line,
                  "%lld,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                  static_cast<long long>(p.id[i]), p.group[i], p.x[i], p.y[i], p.z[i], p.vx[i],
                  p.vy[i], p.vz[i], p.wx[i], p.wy[i], p.wz[i], p.radius[i]);
    out << line;
  }
}

double kinetic_energy(const sim::Particles& p) {
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    e += 0.5 / p.inv_mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
  return e;
}

// The problems of placing the CSV `text`, joined; "" when it is placed.
std::string refusal(const std::string& text, const sim::Case& setup) {
  const fs::path file = temp_file("bad.csv");
  std::ofstream(file) << text;
  sim::State s = sim::make_state(setup);
  try {
    sim::place_from_file(s, setup, file);
  } catch (const sim::InitialStateError& error) {
    return error.what();
  }
  return "";
}

class BedFromAFile : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    setup_ = new sim::Case(small_case());
    state_ = new sim::State(sim::make_state(*setup_));
    sim::prepare_bed(*state_, *setup_);
  }
  static void TearDownTestSuite() {
    delete state_;
    delete setup_;
  }
  static sim::Case* setup_;
  static sim::State* state_;
};
sim::Case* BedFromAFile::setup_ = nullptr;
sim::State* BedFromAFile::state_ = nullptr;

TEST_F(BedFromAFile, ACsvOfTheSettledBedStartsARunAtRest) {
  const fs::path file = temp_file("settled.csv");
  write_csv(file, state_->particles);
  sim::State s = sim::make_state(*setup_);
  sim::place_from_file(s, *setup_, file);
  ASSERT_EQ(s.particles.size(), state_->particles.size());
  // Same particles (matched by id), at the settled positions.
  std::vector<std::size_t> at(s.particles.size());
  for (std::size_t k = 0; k < s.particles.size(); ++k) at[s.particles.id[k]] = k;
  for (std::size_t i = 0; i < state_->particles.size(); ++i) {
    const std::size_t k = at[state_->particles.id[i]];
    EXPECT_EQ(s.particles.z[k], state_->particles.z[i]);
    EXPECT_EQ(s.particles.group[k], state_->particles.group[i]);
  }
  // The springs start from zero, so the bed shifts a little and comes to rest again: its kinetic
  // energy after 0.05 s stays below that of one particle falling one diameter (a bed that
  // exploded, or a wrong mass, would be far above).
  for (int n = 0; n < 250; ++n) sim::step(s);
  const double one_fall = 9.81 * 4e-3 / s.particles.inv_mass[0];
  EXPECT_LT(kinetic_energy(s.particles), one_fall);
}

TEST_F(BedFromAFile, ACheckpointStartsARunWithItsSprings) {
  const fs::path file = temp_file("settled.fbck");
  sim::write_checkpoint(file, *state_, {sim::to_toml(*setup_), {}, {}});
  sim::State s = sim::make_state(*setup_);
  sim::place_from_file(s, *setup_, file);
  EXPECT_EQ(s.time, 0.0);
  EXPECT_FALSE(s.gas_on);
  // The springs came along: as many holding contacts as in the settled bed.
  std::size_t held = 0, held_before = 0;
  for (auto c : s.neighbors.contact) held += c;
  for (auto c : state_->neighbors.contact) held_before += c;
  EXPECT_EQ(held, held_before);
  EXPECT_GT(held, 100u);
  for (int n = 0; n < 250; ++n) sim::step(s);
  EXPECT_LT(kinetic_energy(s.particles), 9.81 * 4e-3 / s.particles.inv_mass[0]);
}

TEST(InitialState, EveryBadRowIsNamedWithTheFix) {
  const sim::Case setup = small_case(4);
  const std::string good_rows =
      "0,0,0.01,0.01,0.01,0,0,0,0,0,0,0.002\n"
      "1,0,0.01,0.02,0.01,0,0,0,0,0,0,0.002\n"
      "2,1,0.01,0.03,0.01,0,0,0,0,0,0,0.002\n";
  EXPECT_EQ(refusal(kHeader + good_rows + "3,1,0.01,0.01,0.03,0,0,0,0,0,0,0.002\n", setup), "");
  const auto expect = [&](const std::string& last_row, const std::string& message) {
    const std::string got = refusal(kHeader + good_rows + last_row, setup);
    EXPECT_NE(got.find(message), std::string::npos) << "expected: " << message << "\ngot: " << got;
  };
  expect("3,1,0.01,0.01,nan,0,0,0,0,0,0,0.002\n", "row 5: a value is not finite");
  expect("3,1,0.01,0.01,0.5,0,0,0,0,0,0,0.002\n",
         "row 5: particle at (0.01, 0.01, 0.5) m lies outside the column");
  expect("3,1,0.01,0.01,0.03,0,0,0,0,0,0,0.003\n",
         "row 5: radius 0.003 m is not the case's 0.002 m");
  expect("3,1,0.01,0.01,0.03,0,0,0,0,0,0,0.002x\n",
         "row 5: column 'radius': '0.002x' is not a number");
  expect("2,1,0.01,0.01,0.03,0,0,0,0,0,0,0.002\n", "row 5: id 2 is also on row 4");
  expect("3,1,0.01,0.012,0.011,0,0,0,0,0,0,0.002\n", "overlaps the particle of row");
  expect("3,1,0.01\n", "row 5: 3 values, the header names 12");
  // Whole numbers beyond int64/int32 were cast (undefined; UBSan under fuzz_particles_csv).
  expect("1e300,1,0.01,0.01,0.03,0,0,0,0,0,0,0.002\n",
         "row 5: id 1e+300 or group 1 is out of range");
  expect("3,-1e10,0.01,0.01,0.03,0,0,0,0,0,0,0.002\n",
         "row 5: id 3 or group -1e+10 is out of range");
  expect("inf,1,0.01,0.01,0.03,0,0,0,0,0,0,0.002\n", "row 5: id inf or group 1 is out of range");
  const std::string short_file = refusal(kHeader + good_rows, setup);
  EXPECT_NE(short_file.find("holds 3 particles, the case 4; set particles.count = 3"),
            std::string::npos)
      << short_file;
  const std::string no_radius = refusal("id,group,x,y,z,vx,vy,vz,wx,wy,wz\n", setup);
  EXPECT_NE(no_radius.find("the header has no column 'radius'"), std::string::npos) << no_radius;
  EXPECT_NE(refusal("", setup).find("empty; expected a header row"), std::string::npos);
}

TEST(InitialState, ColumnsAreNamedAloneOrWithTheirUnitAsFluidbedWritesThem) {
  const fs::path file = temp_file("units.csv");
  {
    std::ofstream out(file);
    out << "radius [m],id,group,x [m],y [m],z [m],vx [m/s],vy [m/s],vz [m/s],wx,wy,wz [rad/s]\n"
        << "0.002,7,1,0.005,0.07,0.03,0.5,0,0,0,0,9\n";
  }
  const sim::ParticleTable t = sim::read_particles_csv(file);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t.id[0], 7);
  EXPECT_EQ(t.x[0], 0.005);
  EXPECT_EQ(t.vx[0], 0.5);
  EXPECT_EQ(t.wz[0], 9.0);
  EXPECT_EQ(t.radius[0], 0.002);
  // A bracket that is not a unit suffix is not read as x in metres.
  {
    std::ofstream out(file);
    out << "id,group,x [m,y,z,vx,vy,vz,wx,wy,wz,radius\n0,0,0.005,0.07,0.03,0,0,0,0,0,0,0.002\n";
  }
  try {
    sim::read_particles_csv(file);
    FAIL() << "'x [m' read as x";
  } catch (const sim::InitialStateError& e) {
    EXPECT_NE(std::string(e.what()).find("column 'x [m': FluidBed reads x in m"), std::string::npos)
        << e.what();
  }
}

// The header's own problems, each refused with the column and the fix: another unit than
// FluidBed's (mm read as m would put the bed 1000x too far), a column named twice, a row longer
// than the header; a UTF-8 byte-order mark (spreadsheets write one) is read past.
TEST(InitialState, OtherUnitsDuplicateColumnsAndLongRowsAreRefused) {
  const fs::path file = temp_file("header.csv");
  const auto problem = [&](const std::string& text) {
    std::ofstream(file, std::ios::binary) << text;
    try {
      sim::read_particles_csv(file);
    } catch (const sim::InitialStateError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string row = "0,0,0.005,0.07,0.03,0,0,0,0,0,0,0.002\n";
  EXPECT_NE(problem("id,group,x [mm],y,z,vx,vy,vz,wx,wy,wz,radius\n" + row)
                .find("column 'x [mm]': FluidBed reads x in m; convert the column to m"),
            std::string::npos);
  EXPECT_NE(problem("id,group,x,y,z,vx [mm/s],vy,vz,wx,wy,wz [deg/s],radius\n" + row)
                .find("column 'wz [deg/s]': FluidBed reads wz in rad/s"),
            std::string::npos);
  EXPECT_NE(problem("id,group,x,y,z,vx,vy,vz,wx,wy,wz,radius,x\n" + row)
                .find("the header names column 'x' 2 times (columns 3 and 13)"),
            std::string::npos);
  EXPECT_NE(problem("id,group,x,y,z,vx,vy,vz,wx,wy,wz,radius\n0,0,0.005,0.07,0.03,0,0,0,0,0,0,"
                    "0.002,7\n")
                .find("13 values, the header names 12"),
            std::string::npos);
  EXPECT_EQ(problem("\xEF\xBB\xBFid,group,x,y,z,vx,vy,vz,wx,wy,wz,radius\n" + row), "");
  EXPECT_EQ(problem("id [-],group [-],x [m],y [m],z [m],vx [m/s],vy [m/s],vz [m/s],wx [rad/s],"
                    "wy [rad/s],wz [rad/s],radius [m]\r\n" +
                    row),
            "");
}

TEST(InitialState, ManyBadRowsAreListedUpToALimit) {
  const sim::Case setup = small_case(100);
  std::string text = kHeader;
  for (int i = 0; i < 100; ++i)
    text += std::to_string(i) + ",0,0.01,0.01,9,0,0,0,0,0,0,0.002\n";  // all above the column
  const std::string got = refusal(text, setup);
  EXPECT_NE(got.find("row 21:"), std::string::npos);
  EXPECT_EQ(got.find("row 22:"), std::string::npos);
  EXPECT_NE(got.find("... and 80 more"), std::string::npos) << got;
}

}  // namespace
