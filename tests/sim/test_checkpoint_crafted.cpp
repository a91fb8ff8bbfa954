// Crafted checkpoints: a valid file with one record changed and its checksum recomputed (as a
// hostile or careless user could make it) is refused with the record's name, never read or
// written past an array (the ASan build runs these), and a file that is not a regular file, or
// is far larger than its header says, is refused before it is read.
#include "sim/case.h"
#include "sim/checkpoint.h"
#include "sim/step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <string>
#include <unistd.h>
#include <vector>

#include "tests/checkpoint_records.h"

namespace {

namespace fs = std::filesystem;

// A 300-particle bed with the gas on (every kind of record present), written once; with three_d
// the gas is the 3-D gas on 2 x 6 x 40 cells (its records besides the 2-D ones).
std::string written_checkpoint(bool three_d) {
  const sim::Case setup = sim::load_case_string(
      R"(
[column]
width = 0.03
height = 0.2
[particles]
count = 300
[gas]
model = "coupled"
cells = [6, 40]
[inlet]
velocity = 2.0
[fill]
max_time = 0.1
)",
      {"numerics.threads=1", three_d ? "gas.cells=[2, 6, 40]" : "gas.cells=[6, 40]"});
  sim::State s = sim::make_state(setup);
  sim::prepare_bed(s, setup);
  sim::enable_gas(s, setup);
  for (int n = 0; n < 20; ++n) sim::step(s);
  const fs::path file =
      fs::temp_directory_path() / ("fluidbed_crafted_" + std::to_string(::getpid()) + ".fbck");
  sim::CheckpointExtras extras;
  extras.case_toml = sim::to_toml(setup);
  sim::write_checkpoint(file, s, extras);
  std::ifstream in(file, std::ios::binary);
  std::string out{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  fs::remove(file);
  return out;
}

const std::string& valid_checkpoint(bool three_d = false) {
  static const std::string bytes[2] = {written_checkpoint(false), written_checkpoint(true)};
  return bytes[three_d ? 1 : 0];
}

using checkpoint_records::drop_last;
using checkpoint_records::Record;
using checkpoint_records::set;

std::vector<Record> records_of(const std::string& file) {
  return checkpoint_records::records_of(file).value();
}

std::string file_of(const std::vector<Record>& records, bool three_d = false) {
  return checkpoint_records::file_of(valid_checkpoint(three_d), records);
}

Record& record(std::vector<Record>& records, const std::string& name) {
  for (Record& r : records)
    if (r.name == name) return r;
  throw std::runtime_error("no record " + name);
}

struct Crafted {
  const char* name;
  std::function<void(std::vector<Record>&)> change;
  const char* expected;  // in the refusal
  bool three_d = false;  // changes the 3-D gas's file
};

void PrintTo(const Crafted& c, std::ostream* out) { *out << c.name; }

std::vector<Crafted> crafted() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto shorter = [](const char* name) {
    return [name](std::vector<Record>& r) { drop_last(record(r, name)); };
  };
  return {
      {"ShortContactFlags", shorter("nl.contact"), "nl.contact holds"},
      {"ShortSpringHx", shorter("nl.hx"), "nl.hx holds"},
      {"ShortGroup", shorter("p.group"), "p.group holds"},
      {"ShortY", shorter("p.y"), "p.y holds"},
      {"ShortTz", shorter("p.tz"), "p.tz holds"},
      {"ShortWallHistory", shorter("p.wall_history"), "p.wall_history holds"},
      {"ShortReferencePositions", shorter("nl.x0"), "nl.x0 holds"},
      {"ShortBand", shorter("nl.band"), "nl.band holds"},
      {"ShortGasField", shorter("gas.kw"), "gas.kw holds"},
      {"HugePartner", [](auto& r) { set<std::uint32_t>(record(r, "nl.partner"), 0, 0xfffffff0u); },
       "nl.partner[0]"},
      {"PartnerBelowItsOwner", [](auto& r) { set<std::uint32_t>(record(r, "nl.partner"), 0, 0u); },
       "nl.partner[0]"},
      {"HugeOwner", [](auto& r) { set<std::uint32_t>(record(r, "nl.owner"), 0, 0xfffffff0u); },
       "nl.owner[0]"},
      {"HugeRowStart",
       [](auto& r) { set<std::uint32_t>(record(r, "nl.row_start"), 1, 0xfffffff0u); },
       "nl.row_start"},
      {"HugeBandStart",
       [](auto& r) { set<std::uint64_t>(record(r, "nl.band_start"), 1, 1ull << 60); },
       "nl.band_start"},
      {"HugeBlockReach",
       [](auto& r) { set<std::uint32_t>(record(r, "nl.block_reach"), 0, 0xfffffff0u); },
       "nl.block_reach"},
      {"GasEveryZero", [](auto& r) { set<std::int64_t>(record(r, "gas_every"), 0, 0); },
       "gas_every = 0"},
      {"GasEveryNegative", [](auto& r) { set<std::int64_t>(record(r, "gas_every"), 0, -3); },
       "gas_every = -3"},
      {"DtZero", [](auto& r) { set<double>(record(r, "dt"), 0, 0.0); }, "dt = 0"},
      {"DtNegative", [](auto& r) { set<double>(record(r, "dt"), 0, -1e-4); }, "dt = -0.0001"},
      // The Hertz flag set on a linear law's file: its stiffness factors are 0 (the kernel would
      // divide by k_t = 0).
      {"HertzFlagOnALinearLaw", [](auto& r) { set<std::uint8_t>(record(r, "law.hertz"), 0, 1); },
       "law.a_pp = 0"},
      {"DtNaN", [=](auto& r) { set<double>(record(r, "dt"), 0, nan); }, "dt = nan"},
      {"TimeNaN", [=](auto& r) { set<double>(record(r, "time"), 0, nan); }, "time = nan"},
      {"StepNegative", [](auto& r) { set<std::int64_t>(record(r, "step"), 0, -5); }, "step = -5"},
      {"UnknownDragModel", [](auto& r) { set<std::int32_t>(record(r, "gas.drag.model"), 0, 7); },
       "gas.drag.model"},
      {"GroupOutOfRange", [](auto& r) { set<std::int32_t>(record(r, "p.group"), 3, 1528852073); },
       "p.group[3]"},
      {"IdTwice", [](auto& r) { set<std::int64_t>(record(r, "p.id"), 1, 0); }, "p.id["},
      {"PositionNaN", [=](auto& r) { set<double>(record(r, "p.x"), 5, nan); }, "outside the box"},
      {"PositionFarOutside", [](auto& r) { set<double>(record(r, "p.z"), 5, 1e6); },
       "outside the box"},
      {"GridLargerThanItsFields", [](auto& r) { set<std::int64_t>(record(r, "gas.nz"), 0, 41); },
       "gas grid"},
      {"GridNegative", [](auto& r) { set<std::int64_t>(record(r, "gas.ny"), 0, -6); }, "gas grid"},
      {"EpsAboveOne", [](auto& r) { set<double>(record(r, "gas.eps"), 2, 1.5); }, "gas.eps[2]"},
      {"RadiusZero", [](auto& r) { set<double>(record(r, "p.radius"), 0, 0.0); }, "p.radius[0]"},
      // The 3-D gas's records: a grid that does not match the fields or the box, a short field
      // (the stencils index it), values out of range.
      {"Gas3GridLargerThanItsFields",
       [](auto& r) { set<std::int64_t>(record(r, "gas3.nx"), 0, 3); }, "3-D gas grid", true},
      {"Gas3GridOffTheDepth", [](auto& r) { set<double>(record(r, "gas3.dx"), 0, 0.02); },
       "do not fill the box", true},
      {"Gas3ShortVelocity", shorter("gas3.u"), "gas3.u holds", true},
      {"Gas3ShortDrag", shorter("gas3.mw"), "gas3.mw holds", true},
      {"Gas3EpsAboveOne", [](auto& r) { set<double>(record(r, "gas3.eps"), 3, 1.5); },
       "gas3.eps[3]", true},
      {"Gas3PressureNaN", [=](auto& r) { set<double>(record(r, "gas3.p"), 0, nan); }, "gas3.p[0]",
       true},
  };
}

class CraftedCheckpoint : public testing::TestWithParam<Crafted> {};

TEST_P(CraftedCheckpoint, IsRefusedWithTheRecordNamed) {
  std::vector<Record> records = records_of(valid_checkpoint(GetParam().three_d));
  GetParam().change(records);
  const fs::path file =
      fs::temp_directory_path() /
      ("fluidbed_crafted_" + std::to_string(::getpid()) + "_" + GetParam().name + ".fbck");
  { std::ofstream(file, std::ios::binary) << file_of(records, GetParam().three_d); }
  sim::State state;
  sim::CheckpointExtras extras;
  try {
    sim::read_checkpoint(file, state, extras);
    ADD_FAILURE() << GetParam().name << " was read as a good checkpoint";
  } catch (const sim::CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().expected), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  fs::remove(file);
}

INSTANTIATE_TEST_SUITE_P(OneRecordChanged, CraftedCheckpoint, testing::ValuesIn(crafted()),
                         [](const testing::TestParamInfo<Crafted>& param_info) {
                           return std::string(param_info.param.name);
                         });

TEST(CraftedCheckpoint, TheUnchangedRecordsReadBack) {
  const fs::path file =
      fs::temp_directory_path() / ("fluidbed_crafted_same_" + std::to_string(::getpid()) + ".fbck");
  for (const bool three_d : {false, true}) {
    {
      std::ofstream(file, std::ios::binary)
          << file_of(records_of(valid_checkpoint(three_d)), three_d);
    }
    sim::State state;
    sim::CheckpointExtras extras;
    EXPECT_NO_THROW(sim::read_checkpoint(file, state, extras));
    EXPECT_EQ(state.particles.size(), 300u);
    EXPECT_EQ(state.gas.three_d, three_d);
  }
  fs::remove(file);
}

TEST(CraftedCheckpoint, ADeviceOrAHugeFileIsRefusedBeforeItIsRead) {
  const fs::path dir =
      fs::temp_directory_path() / ("fluidbed_crafted_dev_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::create_symlink("/dev/zero", dir / "step_000000000009.fbck");
  sim::State state;
  sim::CheckpointExtras extras;
  try {
    sim::read_checkpoint(dir / "step_000000000009.fbck", state, extras);
    ADD_FAILURE() << "/dev/zero was read";
  } catch (const sim::CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
  // 8 GB of zeros (sparse): refused at its header, not read.
  const fs::path sparse = dir / "sparse.fbck";
  { std::ofstream(sparse, std::ios::binary) << "x"; }
  fs::resize_file(sparse, std::uint64_t{8} << 30);
  try {
    sim::read_checkpoint(sparse, state, extras);
    ADD_FAILURE() << "an 8 GB file of zeros was read";
  } catch (const sim::CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("not a FluidBed checkpoint"), std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
