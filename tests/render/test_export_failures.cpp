// ParaView export under failure: a run killed between write and rename leaves every listed file
// complete, and missing, truncated, foreign or unwritable files are refused naming the path.
#include <gtest/gtest.h>

#include "tests/render/export_test_support.h"

namespace {

using namespace export_test;

// --- A run killed between write and rename ---

class ExportCrash : public ExportTest {
 protected:
  // Every file a .pvd lists is complete: it reads back as the snapshot of that time.
  void expect_listed_files_complete(const fs::path& dir) {
    for (const auto& e : render::PvdSeries::read(dir / "particles.pvd"))
      EXPECT_EQ(render::read_particles_snapshot(dir / e.file)->time_since_gas_on, e.time) << e.file;
    for (const auto& e : render::PvdSeries::read(dir / "gas.pvd"))
      EXPECT_EQ(render::read_gas_vti(dir / e.file).pressure[0], 1000.0 + e.time) << e.file;
  }
};

TEST_F(ExportCrash, KilledThirdWriteLeavesTheFirstTwoIntact) {
  const fs::path out = dir_ / "vtk";
  render::VtkExporter exporter(out, {});
  const sim::Snapshot a = make_snapshot(200, 0.01, 1), b = make_snapshot(200, 0.02, 2);
  std::vector<fs::path> renamed;
  exporter.before_rename = [&](const fs::path& tmp) { renamed.push_back(tmp); };
  exporter.write(a);
  exporter.write(b);
  // The hook sees each temporary, in the folder, in write order: the column and the script on the
  // first write only, both data files, then the .pvds.
  ASSERT_EQ(renamed.size(), 10u);
  EXPECT_EQ(renamed[0], out / "column.vtp.tmp");
  EXPECT_EQ(renamed[1], out / "open_in_paraview.py.tmp");
  EXPECT_EQ(renamed[2], out / "particles_000000.vtu.tmp");
  EXPECT_EQ(renamed[6], out / "particles_000001.vtu.tmp");
  EXPECT_EQ(renamed[7], out / "gas_000001.vti.tmp");
  EXPECT_EQ(renamed[8], out / "particles.pvd.tmp");
  EXPECT_EQ(renamed[9], out / "gas.pvd.tmp");

  exporter.before_rename = [](const fs::path& tmp) {
    throw std::runtime_error("killed before renaming " + tmp.string());
  };
  EXPECT_THROW(exporter.write(make_snapshot(200, 0.03, 3)), std::runtime_error);
  EXPECT_EQ(exporter.count(), 2u);
  expect_same_particles(*render::read_particles_snapshot(out / "particles_000000.vtu"), a);
  expect_same_particles(*render::read_particles_snapshot(out / "particles_000001.vtu"), b);
  expect_same_gas(render::read_gas_vti(out / "gas_000001.vti"), b.gas);
  for (const char* series : {"particles.pvd", "gas.pvd"}) {
    const auto entries = render::PvdSeries::read(out / series);
    ASSERT_EQ(entries.size(), 2u) << series;
    EXPECT_EQ(entries[0].time, 0.01);
    EXPECT_EQ(entries[1].time, 0.02);
  }
  EXPECT_FALSE(fs::exists(out / "particles_000002.vtu"));
  EXPECT_FALSE(fs::exists(out / "gas_000002.vti"));

  // The next write takes index 2 and the series goes on.
  exporter.before_rename = nullptr;
  const sim::Snapshot c = make_snapshot(200, 0.04, 4);
  exporter.write(c);
  EXPECT_EQ(exporter.count(), 3u);
  const auto entries = render::PvdSeries::read(out / "particles.pvd");
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[2].time, 0.04);
  EXPECT_EQ(entries[2].file, "particles_000002.vtu");
  expect_same_particles(*render::read_particles_snapshot(out / "particles_000002.vtu"), c);
  expect_same_gas(render::read_gas_vti(out / "gas_000002.vti"), c.gas);
  EXPECT_EQ(render::PvdSeries::read(out / "gas.pvd").size(), 3u);
  expect_listed_files_complete(out);
}

// The crash at each of the four renames of a write: the .pvd files only ever list complete files,
// and the retry leaves both series with exactly three entries.
class ExportCrashPoint : public ExportCrash, public ::testing::WithParamInterface<int> {};

TEST_P(ExportCrashPoint, ListedFilesStayCompleteAndTheRetryContinues) {
  const fs::path out = dir_ / "vtk";
  render::VtkExporter exporter(out, {sim::VtkCompression::lz4});
  exporter.write(make_snapshot(100, 0.01, 1));
  exporter.write(make_snapshot(100, 0.02, 2));
  int renames = 0;
  exporter.before_rename = [&](const fs::path& tmp) {
    if (renames++ == GetParam()) throw std::runtime_error("killed at " + tmp.string());
  };
  EXPECT_THROW(exporter.write(make_snapshot(100, 0.03, 3)), std::runtime_error);
  EXPECT_EQ(exporter.count(), 2u);
  expect_listed_files_complete(out);
  const auto listed = render::PvdSeries::read(out / "particles.pvd").size();
  EXPECT_EQ(listed, GetParam() < 3 ? 2u : 3u);  // particles.pvd is renamed third
  EXPECT_EQ(render::PvdSeries::read(out / "gas.pvd").size(), 2u);

  exporter.before_rename = nullptr;
  exporter.write(make_snapshot(100, 0.04, 4));
  for (const char* series : {"particles.pvd", "gas.pvd"}) {
    const auto entries = render::PvdSeries::read(out / series);
    ASSERT_EQ(entries.size(), 3u) << series;
    EXPECT_EQ(entries[2].time, 0.04) << series;
  }
  EXPECT_EQ(render::read_particles_snapshot(out / "particles_000002.vtu")->step, 4);
  expect_listed_files_complete(out);
}

INSTANTIATE_TEST_SUITE_P(ExportAtEachRename, ExportCrashPoint, ::testing::Values(0, 1, 2, 3));

// --- Bad input ---

class ExportBadInput : public ExportTest {};

TEST_F(ExportBadInput, MissingFilesThrowWithThePath) {
  const fs::path p = dir_ / "nowhere" / "particles_000000.vtp";
  expect_error_naming([&] { render::read_particles_snapshot(p); }, p);
  expect_error_naming([&] { render::read_gas_vti(p); }, p);
  expect_error_naming([&] { render::inspect_vtk_file(p); }, p);
  expect_error_naming([&] { render::PvdSeries::read(p); }, p);
  expect_error_naming([&] { render::read_particles_snapshot(dir_); }, dir_);  // a folder
}

TEST_F(ExportBadInput, TruncatedFilesThrowWithThePath) {
  const sim::Snapshot s = make_snapshot(300, 0.5, 5);
  for (const sim::VtkCompression c :
       {sim::VtkCompression::none, sim::VtkCompression::zlib, sim::VtkCompression::lz4}) {
    const fs::path vtp = dir_ / "whole.vtp", vti = dir_ / "whole.vti";
    render::write_particles_vtp(s, vtp, {c});
    render::write_gas_vti(s, vti, {c});
    for (const fs::path& whole : {vtp, vti}) {
      const std::string text = read_text(whole);
      const std::size_t data = text.find("<AppendedData encoding=\"raw\">");
      const std::size_t end = text.rfind("</AppendedData>");
      ASSERT_NE(data, std::string::npos);
      ASSERT_NE(end, std::string::npos);
      // Empty, inside the XML header, just into the binary data, half way, the last data byte.
      for (const std::size_t cut :
           {std::size_t{0}, std::size_t{60}, data + 40, text.size() / 2, end - 4}) {
        SCOPED_TRACE(whole.filename().string() + " cut at " + std::to_string(cut) + " of " +
                     std::to_string(text.size()) + ", compression " +
                     std::to_string(static_cast<int>(c)));
        const fs::path cut_file = dir_ / ("cut" + whole.extension().string());
        truncate_copy(whole, cut_file, cut);
        if (whole == vtp)
          expect_error_naming([&] { render::read_particles_snapshot(cut_file); }, cut_file);
        else
          expect_error_naming([&] { render::read_gas_vti(cut_file); }, cut_file);
      }
    }
  }
}

TEST_F(ExportBadInput, WrongKindOfFileThrowsWithThePath) {
  const sim::Snapshot s = make_snapshot(30, 0.5, 5);
  render::write_particles_vtp(s, dir_ / "p.vtp", {});
  render::write_gas_vti(s, dir_ / "g.vti", {});
  expect_error_naming([&] { render::read_particles_snapshot(dir_ / "g.vti"); }, dir_ / "g.vti");
  expect_error_naming([&] { render::read_gas_vti(dir_ / "p.vtp"); }, dir_ / "p.vtp");
  expect_error_naming([&] { render::PvdSeries::read(dir_ / "p.vtp"); }, dir_ / "p.vtp");
}

TEST_F(ExportBadInput, AThreeDGasFileWithoutADepthSpacingHasNoSlice) {
  // A 3-D gas file whose x spacing was edited to 0 or below: its slice through X = x cannot be
  // found (x / dx), so asking for one is refused naming the file; its depth average needs no
  // spacing and still reads.
  sim::Snapshot s = make_snapshot(20, 0.01, 5);
  sim::GasField3& g = s.gas3;
  g.nx = 3, g.ny = 4, g.nz = 5, g.dx = 0.004, g.dy = 0.15 / 4, g.dz = 0.9 / 5;
  for (int c = 0; c < g.nx * g.ny * g.nz; ++c) {
    g.eps.push_back(0.5);
    g.pressure.push_back(1.0 * c);
    for (auto* u : {&g.ux, &g.uy, &g.uz}) u->push_back(0.0);
  }
  const fs::path whole = dir_ / "gas3.vti";
  render::write_gas_vti(s, whole, {sim::VtkCompression::none});
  const std::string text = read_text(whole);
  const std::size_t at = text.find("Spacing=\"");
  ASSERT_NE(at, std::string::npos);
  const std::size_t first = at + 9, end = text.find(' ', first);
  for (const std::string bad : {"0", "-0.004", "0e0"}) {
    SCOPED_TRACE("x spacing " + bad);
    const fs::path edited = dir_ / "edited.vti";
    std::ofstream(edited, std::ios::binary) << text.substr(0, first) << bad << text.substr(end);
    expect_error_naming([&] { render::read_gas_vti(edited, 0.006); }, edited);
    EXPECT_EQ(render::read_gas_vti(edited).eps.size(), 20u);
  }
}

TEST_F(ExportBadInput, UnwritableTargetsThrowWithThePath) {
  const sim::Snapshot s = make_snapshot(30, 0.5, 5);
  const fs::path p = dir_ / "no_such_folder" / "p.vtp";
  expect_error_naming([&] { render::write_particles_vtp(s, p, {}); }, p);
  expect_error_naming([&] { render::write_gas_vti(s, dir_ / "no_such_folder" / "g.vti", {}); },
                      dir_ / "no_such_folder" / "g.vti");
  render::PvdSeries series(dir_ / "no_such_folder" / "s.pvd");
  expect_error_naming([&] { series.add(0.0, "a.vtp"); }, dir_ / "no_such_folder" / "s.pvd");
  EXPECT_TRUE(series.entries().empty());
  EXPECT_FALSE(fs::exists(dir_ / "no_such_folder"));
}

TEST_F(ExportBadInput, InconsistentSnapshotsAreRefused) {
  sim::Snapshot s = make_snapshot(30, 0.5, 5);
  s.vy.pop_back();
  EXPECT_THROW(render::write_particles_vtp(s, dir_ / "p.vtp", {}), std::invalid_argument);
  sim::Snapshot g = make_snapshot(30, 0.5, 5);
  g.gas.drag_z.pop_back();
  EXPECT_THROW(render::write_gas_vti(g, dir_ / "g.vti", {}), std::invalid_argument);
  EXPECT_THROW(render::write_gas_vti(make_snapshot(30, 0.5, 5, false), dir_ / "g.vti", {}),
               std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir_ / "p.vtp"));
  EXPECT_FALSE(fs::exists(dir_ / "g.vti"));
}

}  // namespace
