// Checkpoints: a state written and read back continues bit for bit as the state that never
// stopped (with the gas on, at 1 and 2 threads, and across thread counts); damaged, cut or
// foreign files are refused with the path and the cause.
#include "sim/case.h"
#include "sim/checkpoint.h"
#include "sim/step.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>
#include <vector>

#include "tests/sim/state_differences.h"

namespace {

namespace fs = std::filesystem;
using test_support::differences;

// A 600-particle bed at 20 degrees with the gas on at 2.5 m/s (it bubbles and circulates, so a
// missing spring, flag or gas field shows within a few hundred steps).
sim::Case coupled_case(int threads, const std::vector<std::string>& more = {}) {
  std::vector<std::string> overrides = {"numerics.threads=" + std::to_string(threads)};
  overrides.insert(overrides.end(), more.begin(), more.end());
  return sim::load_case_string(R"(
[column]
width = 0.04
height = 0.25
angle_deg = 20.0
[particles]
count = 600
[gas]
model = "coupled"
cells = [8, 50]
[inlet]
velocity = 2.5
[fill]
max_time = 0.15
)",
                               overrides);
}

sim::State started_bed(const sim::Case& setup) {
  sim::State s = sim::make_state(setup);
  sim::prepare_bed(s, setup);
  sim::enable_gas(s, setup);
  for (int n = 0; n < 150; ++n) sim::step(s);
  return s;
}

// One folder per test process: ctest runs the tests of this file side by side.
fs::path temp_file(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("fluidbed_checkpoint_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

void expect_resume_is_exact(int threads_before, int threads_after) {
  const sim::Case setup = coupled_case(threads_before);
  sim::State original = started_bed(setup);
  const fs::path file = temp_file("resume_" + std::to_string(threads_before) + "_" +
                                  std::to_string(threads_after) + ".fbck");
  sim::CheckpointExtras extras;
  extras.case_toml = sim::to_toml(setup);
  extras.numbers["frames"] = 7;
  extras.texts["phase"] = "run";
  sim::write_checkpoint(file, original, extras);

  const sim::Case again = coupled_case(threads_after);
  sim::State resumed = sim::make_state(again);
  sim::CheckpointExtras read;
  sim::read_checkpoint(file, resumed, read);
  EXPECT_EQ(read.case_toml, extras.case_toml);
  EXPECT_EQ(read.numbers.at("frames"), 7);
  EXPECT_EQ(read.texts.at("phase"), "run");
  EXPECT_EQ(resumed.threads, threads_after);
  EXPECT_EQ(differences(original, resumed), 0u) << "the state read back differs";

  // 400 more steps (several list rebuilds and 400 gas steps) on both.
  for (int n = 0; n < 400; ++n) {
    sim::step(original);
    sim::step(resumed);
  }
  EXPECT_GT(resumed.neighbors.builds, 0);
  EXPECT_EQ(differences(original, resumed), 0u) << "the resumed run went another way";
}

TEST(Checkpoint, ResumedCoupledRunIsBitIdenticalOnOneThread) { expect_resume_is_exact(1, 1); }
TEST(Checkpoint, ResumedCoupledRunIsBitIdenticalOnTwoThreads) { expect_resume_is_exact(2, 2); }
TEST(Checkpoint, ResumingOnAnotherThreadCountChangesNothing) { expect_resume_is_exact(1, 2); }

TEST(Checkpoint, AHertzMindlinRunResumesAsHertzMindlin) {
  // The law's Hertz constants are in the file: read into a state made from the linear case, the
  // resumed run is still Hertz-Mindlin and bit-identical to the run that never stopped.
  const std::vector<std::string> hertz = {"contact.model=\"hertz\"",
                                          "contact.youngs_modulus=2.4e6"};
  const sim::Case setup = coupled_case(1, hertz);
  sim::State original = started_bed(setup);
  const fs::path file = temp_file("resume_hertz.fbck");
  sim::write_checkpoint(file, original, {});
  sim::State resumed = sim::make_state(coupled_case(1));
  ASSERT_FALSE(resumed.law.hertz);
  sim::CheckpointExtras read;
  sim::read_checkpoint(file, resumed, read);
  EXPECT_TRUE(resumed.law.hertz);
  EXPECT_EQ(resumed.law.a_pp, original.law.a_pp);
  EXPECT_EQ(resumed.law.g_n_pw, original.law.g_n_pw);
  for (int n = 0; n < 400; ++n) {
    sim::step(original);
    sim::step(resumed);
  }
  EXPECT_EQ(differences(original, resumed), 0u) << "the resumed run went another way";
}

TEST(Checkpoint, A3DGasRunResumesBitIdentical) {
  // The 3-D gas's fields are in the file (the 2-D ones are only its depth averages): read into a
  // state made from the depth-averaged case, the run resumes as the 3-D gas, bit for bit, on the
  // band Cholesky (2 x 8 = 16 cells a layer) and on warm-started conjugate gradients (8 x 8 = 64,
  // the warm start being the stored pressure).
  for (const std::vector<std::string>& grid :
       {std::vector<std::string>{"gas.cells=[2, 8, 50]"},
        std::vector<std::string>{"gas.cells=[8, 8, 50]", "column.depth=0.04"}}) {
    const sim::Case setup = coupled_case(1, grid);
    sim::State original = started_bed(setup);
    ASSERT_TRUE(original.gas.three_d);
    const fs::path file = temp_file("resume_3d.fbck");
    sim::write_checkpoint(file, original, {});
    sim::State resumed = sim::make_state(coupled_case(1));
    sim::CheckpointExtras read;
    sim::read_checkpoint(file, resumed, read);
    ASSERT_TRUE(resumed.gas.three_d);
    EXPECT_EQ(resumed.gas.band_solver, original.gas.band_solver);
    for (int n = 0; n < 400; ++n) {
      sim::step(original);
      sim::step(resumed);
    }
    EXPECT_EQ(differences(original, resumed), 0u) << "the resumed run went another way";
    EXPECT_EQ(original.gas.g3.p, resumed.gas.g3.p);
    EXPECT_EQ(original.gas.g3.vel[0], resumed.gas.g3.vel[0]);
    EXPECT_GT(original.gas.stats.pressure_iterations + (original.gas.band_solver ? 1 : 0), 0);
  }
}

TEST(Checkpoint, ADifferentStateIsNotMistakenForTheSame) {
  // The comparison above must see a difference: one step apart is not "identical".
  const sim::Case setup = coupled_case(1);
  sim::State a = started_bed(setup);
  sim::State b = a;
  sim::step(b);
  EXPECT_GT(differences(a, b), 100u);
}

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

// The message of reading `file`, "" when it is read.
std::string refusal(const fs::path& file) {
  sim::State s;
  sim::CheckpointExtras extras;
  try {
    sim::read_checkpoint(file, s, extras);
  } catch (const sim::CheckpointError& error) {
    return error.what();
  }
  return "";
}

TEST(Checkpoint, DamagedCutForeignAndOtherVersionFilesAreRefused) {
  sim::Case setup = coupled_case(1);
  sim::State s = sim::make_state(setup);
  sim::prepare_bed(s, setup);
  const fs::path good = temp_file("good.fbck");
  sim::write_checkpoint(good, s, {sim::to_toml(setup), {}, {}});
  ASSERT_EQ(refusal(good), "");
  EXPECT_FALSE(fs::exists(fs::path(good.string() + ".tmp"))) << "temporary left behind";
  const std::string bytes = bytes_of(good);

  const fs::path flipped = temp_file("flipped.fbck");
  std::string altered = bytes;
  altered[altered.size() / 2] ^= 0x10;
  write_bytes(flipped, altered);
  EXPECT_NE(refusal(flipped).find("checksum does not match"), std::string::npos)
      << refusal(flipped);
  EXPECT_NE(refusal(flipped).find(flipped.string()), std::string::npos);

  const fs::path cut = temp_file("cut.fbck");
  write_bytes(cut, bytes.substr(0, bytes.size() - 100));
  EXPECT_NE(refusal(cut).find("cut short"), std::string::npos) << refusal(cut);

  const fs::path version = temp_file("version.fbck");
  std::string other = bytes;
  other[8] = static_cast<char>(sim::kCheckpointVersion + 1);
  write_bytes(version, other);
  EXPECT_NE(refusal(version).find("format version " + std::to_string(sim::kCheckpointVersion + 1)),
            std::string::npos)
      << refusal(version);

  const fs::path foreign = temp_file("foreign.fbck");
  write_bytes(foreign, "id,group,x,y,z\n0,0,1,2,3\n");
  EXPECT_NE(refusal(foreign).find("not a FluidBed checkpoint"), std::string::npos);

  EXPECT_NE(refusal(temp_file("absent.fbck")).find("cannot open"), std::string::npos);
}

TEST(Checkpoint, AnUnwritableFolderIsReportedWithThePath) {
  sim::Case setup = coupled_case(1);
  sim::State s = sim::make_state(setup);
  const fs::path file = temp_file("no_such_folder") / "deeper" / "state.fbck";
  try {
    sim::write_checkpoint(file, s, {});
    FAIL() << "wrote into a folder that does not exist";
  } catch (const sim::CheckpointError& error) {
    EXPECT_NE(std::string(error.what()).find("cannot write the checkpoint"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("deeper"), std::string::npos);
  }
}

}  // namespace
