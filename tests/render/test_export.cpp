// ParaView export: .vtp / .vti round trips through VTK's XML readers, the .pvd series, a run
// killed between write and rename, and damaged or missing files.
#include "sim/snapshot.h"

#include "render/vtk_export.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

// --- Helpers ---

// A snapshot with a distinct value in every slot (so a swapped array or an off-by-one shows):
// n particles in two tracer groups and, if gas, a 15 x 100 gas field. A few particles carry
// values that only survive a bit-exact path (NaN, -0, a subnormal, infinity, DBL_MAX).
sim::Snapshot make_snapshot(std::size_t n, double time, std::int64_t step, bool gas = true) {
  sim::Snapshot s;
  s.time = time;
  s.step = step;
  s.angle_deg = 12.5 + 1e-13;
  s.inlet_velocity = 0.3 / 7.0;
  s.box = {0.0123, 0.1503, 0.9001};
  auto fill = [n](std::vector<double>& v, double scale, double phase) {
    v.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      v[i] = scale * std::sin(phase + 0.7 * static_cast<double>(i)) + 1e-9 * static_cast<double>(i);
  };
  fill(s.x, 0.006, 0.1), fill(s.y, 0.07, 0.2), fill(s.z, 0.4, 0.3);
  fill(s.vx, 0.5, 0.4), fill(s.vy, 0.6, 0.5), fill(s.vz, 0.7, 0.6);
  fill(s.wx, 80, 0.7), fill(s.wy, 90, 0.8), fill(s.wz, 100, 0.9);
  fill(s.fx, 1e-4, 1.0), fill(s.fy, 2e-4, 1.1), fill(s.fz, 3e-4, 1.2);
  s.radius.resize(n);
  s.group.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.radius[i] = 5e-4 * (1.0 + 1e-3 * static_cast<double>(i) / 3.0);
    s.group[i] = (i % 3 == 0) ? 1 : 0;
  }
  if (n > 12) {
    s.fz[7] = std::numeric_limits<double>::quiet_NaN();
    s.fx[8] = -0.0;
    s.fy[9] = std::numeric_limits<double>::denorm_min();
    s.vx[10] = std::numeric_limits<double>::max();
    s.vy[11] = -std::numeric_limits<double>::infinity();
  }
  if (gas) {
    sim::GasField& g = s.gas;
    g.ny = 15;
    g.nz = 100;
    g.dy = s.box.ly / g.ny;
    g.dz = s.box.lz / g.nz;
    const std::size_t cells = 15 * 100;
    for (auto* v : {&g.eps, &g.pressure, &g.uy, &g.uz, &g.drag_y, &g.drag_z}) v->resize(cells);
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j) {
        const std::size_t c = static_cast<std::size_t>(k) * 15 + static_cast<std::size_t>(j);
        g.eps[c] = 0.4 + 0.5 * (j + 100.0 * k) / 10015.0;  // tells (j, k) from (k, j)
        g.pressure[c] = 1000.0 - 9.81 * k - 1e-3 * j + time;
        g.uy[c] = 0.01 * j - 0.001 * k;
        g.uz[c] = 0.2 + 1e-4 * c;
        g.drag_y[c] = -1.5 * j / 7.0;
        g.drag_z[c] = 3.0 * k / 11.0 + 1e-6 * j;
      }
  }
  return s;
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Bit-for-bit equal (NaN payloads and the sign of zero included); reports the first difference.
void expect_bits(const std::vector<double>& got, const std::vector<double>& want,
                 const char* what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < want.size(); ++i)
    if (bits(got[i]) != bits(want[i])) {
      ADD_FAILURE() << what << "[" << i << "]: got " << got[i] << ", want " << want[i];
      return;
    }
}

void expect_same_particles(const sim::Snapshot& got, const sim::Snapshot& want) {
  EXPECT_EQ(bits(got.time), bits(want.time));
  EXPECT_EQ(got.step, want.step);
  EXPECT_EQ(bits(got.angle_deg), bits(want.angle_deg));
  EXPECT_EQ(bits(got.inlet_velocity), bits(want.inlet_velocity));
  EXPECT_EQ(bits(got.box.lx), bits(want.box.lx));
  EXPECT_EQ(bits(got.box.ly), bits(want.box.ly));
  EXPECT_EQ(bits(got.box.lz), bits(want.box.lz));
  ASSERT_EQ(got.size(), want.size());
  expect_bits(got.x, want.x, "x");
  expect_bits(got.y, want.y, "y");
  expect_bits(got.z, want.z, "z");
  expect_bits(got.vx, want.vx, "vx");
  expect_bits(got.vy, want.vy, "vy");
  expect_bits(got.vz, want.vz, "vz");
  expect_bits(got.wx, want.wx, "wx");
  expect_bits(got.wy, want.wy, "wy");
  expect_bits(got.wz, want.wz, "wz");
  expect_bits(got.fx, want.fx, "fx");
  expect_bits(got.fy, want.fy, "fy");
  expect_bits(got.fz, want.fz, "fz");
  expect_bits(got.radius, want.radius, "radius");
  EXPECT_EQ(got.group, want.group);
  EXPECT_TRUE(got.gas.empty());
}

void expect_same_gas(const sim::GasField& got, const sim::GasField& want) {
  EXPECT_EQ(got.ny, want.ny);
  EXPECT_EQ(got.nz, want.nz);
  EXPECT_EQ(bits(got.dy), bits(want.dy));
  EXPECT_EQ(bits(got.dz), bits(want.dz));
  expect_bits(got.eps, want.eps, "eps");
  expect_bits(got.pressure, want.pressure, "pressure");
  expect_bits(got.uy, want.uy, "uy");
  expect_bits(got.uz, want.uz, "uz");
  expect_bits(got.drag_y, want.drag_y, "drag_y");
  expect_bits(got.drag_z, want.drag_z, "drag_z");
}

const render::VtkArrayInfo* find_array(const render::VtkFileInfo& info, const std::string& where,
                                       const std::string& name) {
  for (const auto& a : info.arrays)
    if (a.where == where && a.name == name) return &a;
  return nullptr;
}

void expect_array(const render::VtkFileInfo& info, const std::string& where,
                  const std::string& name, const std::string& type, int components,
                  std::int64_t tuples) {
  const render::VtkArrayInfo* a = find_array(info, where, name);
  ASSERT_NE(a, nullptr) << where << " array " << name << " missing";
  EXPECT_EQ(a->type, type) << name;
  EXPECT_EQ(a->components, components) << name;
  EXPECT_EQ(a->tuples, tuples) << name;
}

// The field data every file carries, checked exactly.
void expect_field_data(const render::VtkFileInfo& info, const sim::Snapshot& s) {
  const auto value = [&](const char* name) -> std::vector<double> {
    const render::VtkArrayInfo* a = find_array(info, "field", name);
    return a ? a->values : std::vector<double>{};
  };
  expect_array(info, "field", "time", "Float64", 1, 1);
  expect_array(info, "field", "step", "Int64", 1, 1);
  expect_array(info, "field", "angle_deg", "Float64", 1, 1);
  expect_array(info, "field", "inlet_velocity", "Float64", 1, 1);
  expect_array(info, "field", "box", "Float64", 3, 1);
  expect_bits(value("time"), {s.time}, "time");
  expect_bits(value("step"), {static_cast<double>(s.step)}, "step");
  expect_bits(value("angle_deg"), {s.angle_deg}, "angle_deg");
  expect_bits(value("inlet_velocity"), {s.inlet_velocity}, "inlet_velocity");
  expect_bits(value("box"), {s.box.lx, s.box.ly, s.box.lz}, "box");
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The XML header of a VTK file with appended data (everything before the raw bytes).
std::string xml_header(const fs::path& p) {
  const std::string text = read_text(p);
  return text.substr(0, text.find("<AppendedData"));
}

void truncate_copy(const fs::path& from, const fs::path& to, std::size_t bytes) {
  const std::string text = read_text(from);
  std::ofstream out(to, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(std::min(bytes, text.size())));
}

// f() must throw a std::runtime_error whose message names path.
template <class F>
void expect_error_naming(F&& f, const fs::path& path) {
  try {
    f();
    ADD_FAILURE() << "no exception for " << path;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos)
        << "message does not name " << path << ": " << e.what();
  }
}

// A fresh folder per test, removed afterwards.
class ExportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* t = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(t->test_suite_name()) + "_" + t->name();
    for (char& c : name)
      if (c == '/') c = '_';
    dir_ =
        fs::temp_directory_path() / ("fluidbed_export_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

std::string compression_name(const ::testing::TestParamInfo<render::Compression>& p) {
  switch (p.param) {
    case render::Compression::none:
      return "none";
    case render::Compression::zlib:
      return "zlib";
    case render::Compression::lz4:
      return "lz4";
  }
  return "unknown";
}

// --- Round trips, for each compression ---

class ExportRoundTrip : public ExportTest,
                        public ::testing::WithParamInterface<render::Compression> {};

TEST_P(ExportRoundTrip, ParticlesReadBackBitExact) {
  const sim::Snapshot s = make_snapshot(300, 1.25 + 1e-15, 6250);
  const fs::path p = dir_ / "p.vtp";
  render::write_particles_vtp(s, p, {GetParam()});
  const auto back = render::read_particles_vtp(p);
  ASSERT_NE(back, nullptr);
  expect_same_particles(*back, s);
  EXPECT_EQ(back->diagnostics.step, 0);  // diagnostics left default
  EXPECT_EQ(back->diagnostics.kinetic_energy, 0.0);
  EXPECT_FALSE(fs::exists(dir_ / "p.vtp.tmp"));
}

TEST_P(ExportRoundTrip, ParticleFileHasTheArraysParaViewShows) {
  const sim::Snapshot s = make_snapshot(300, 0.5, 2500);
  const fs::path p = dir_ / "p.vtp";
  render::write_particles_vtp(s, p, {GetParam()});
  const render::VtkFileInfo info = render::inspect_vtk_file(p);
  EXPECT_EQ(info.data_type, "PolyData");
  EXPECT_EQ(info.points, 300);
  EXPECT_EQ(info.cells, 300);  // one vertex cell per particle, nothing else
  EXPECT_EQ(info.vertex_cells, 300);
  ASSERT_EQ(info.arrays.size(), 6u + 5u);
  expect_array(info, "point", "id", "Int64", 1, 300);
  expect_array(info, "point", "group", "Int32", 1, 300);
  expect_array(info, "point", "radius", "Float64", 1, 300);
  expect_array(info, "point", "velocity", "Float64", 3, 300);
  expect_array(info, "point", "angular_velocity", "Float64", 3, 300);
  expect_array(info, "point", "force", "Float64", 3, 300);
  expect_field_data(info, s);
  const render::VtkArrayInfo* id = find_array(info, "point", "id");
  const render::VtkArrayInfo* group = find_array(info, "point", "group");
  const render::VtkArrayInfo* velocity = find_array(info, "point", "velocity");
  ASSERT_TRUE(id && group && velocity);
  for (std::size_t i = 0; i < 300; ++i) {
    EXPECT_EQ(id->values[i], static_cast<double>(i));
    EXPECT_EQ(group->values[i], s.group[i]);
  }
  EXPECT_EQ(bits(velocity->values[3 * 20 + 2]), bits(s.vz[20]));  // tuple-major (vx, vy, vz)

  // What ParaView parses: appended raw data, 64-bit headers, Float64 points, the compressor.
  const std::string header = xml_header(p);
  EXPECT_NE(header.find("header_type=\"UInt64\""), std::string::npos) << header;
  EXPECT_NE(read_text(p).find("<AppendedData encoding=\"raw\">"), std::string::npos);
  EXPECT_NE(header.find("<Points>\n        <DataArray type=\"Float64\" Name=\"Points\" "
                        "NumberOfComponents=\"3\" format=\"appended\""),
            std::string::npos)
      << header;
  const char* compressor = GetParam() == render::Compression::zlib  ? "vtkZLibDataCompressor"
                           : GetParam() == render::Compression::lz4 ? "vtkLZ4DataCompressor"
                                                                    : nullptr;
  if (compressor)
    EXPECT_NE(header.find(std::string("compressor=\"") + compressor + "\""), std::string::npos)
        << header;
  else
    EXPECT_EQ(header.find("compressor="), std::string::npos) << header;
}

TEST_P(ExportRoundTrip, GasReadsBackBitExactOnTheRightGrid) {
  const sim::Snapshot s = make_snapshot(20, 0.75, 3750);
  const fs::path p = dir_ / "g.vti";
  render::write_gas_vti(s, p, {GetParam()});
  expect_same_gas(render::read_gas_vti(p), s.gas);

  const render::VtkFileInfo info = render::inspect_vtk_file(p);
  EXPECT_EQ(info.data_type, "ImageData");
  EXPECT_EQ(info.dimensions[0], 2);
  EXPECT_EQ(info.dimensions[1], 16);
  EXPECT_EQ(info.dimensions[2], 101);
  EXPECT_EQ(info.cells, 1500);
  EXPECT_EQ(bits(info.spacing[0]), bits(s.box.lx));
  EXPECT_EQ(bits(info.spacing[1]), bits(s.gas.dy));
  EXPECT_EQ(bits(info.spacing[2]), bits(s.gas.dz));
  for (double o : info.origin) EXPECT_EQ(o, 0.0);
  ASSERT_EQ(info.arrays.size(), 4u + 5u);
  expect_array(info, "cell", "eps", "Float64", 1, 1500);
  expect_array(info, "cell", "pressure", "Float64", 1, 1500);
  expect_array(info, "cell", "gas_velocity", "Float64", 3, 1500);
  expect_array(info, "cell", "drag", "Float64", 3, 1500);
  expect_field_data(info, s);
  // VTK's cell (j, k) is id j + 15 k; the x components are zero.
  const render::VtkArrayInfo* eps = find_array(info, "cell", "eps");
  const render::VtkArrayInfo* u = find_array(info, "cell", "gas_velocity");
  const render::VtkArrayInfo* drag = find_array(info, "cell", "drag");
  ASSERT_TRUE(eps && u && drag);
  EXPECT_EQ(bits(eps->values[7 + 15 * 42]), bits(0.4 + 0.5 * (7 + 4200.0) / 10015.0));
  for (std::size_t c = 0; c < 1500; ++c) {
    EXPECT_EQ(bits(u->values[3 * c]), bits(0.0)) << c;
    EXPECT_EQ(bits(drag->values[3 * c]), bits(0.0)) << c;
    EXPECT_EQ(bits(u->values[3 * c + 2]), bits(s.gas.uz[c])) << c;
  }
}

INSTANTIATE_TEST_SUITE_P(ExportCompressions, ExportRoundTrip,
                         ::testing::Values(render::Compression::none, render::Compression::zlib,
                                           render::Compression::lz4),
                         compression_name);

class ExportFiles : public ExportTest {};

TEST_F(ExportFiles, CompressionMakesFilesSmaller) {
  const sim::Snapshot s = make_snapshot(2000, 1.0, 1);
  std::uintmax_t size[3];
  const char* names[3] = {"p0.vtp", "p1.vtp", "p2.vtp"};
  for (int c = 0; c < 3; ++c) {
    const fs::path p = dir_ / names[c];
    render::write_particles_vtp(s, p, {static_cast<render::Compression>(c)});
    size[c] = fs::file_size(p);
  }
  // Raw: 2000 x (24 points + 8 id + 4 group + 8 radius + 72 vectors + 16 vertex cells) bytes.
  EXPECT_GT(size[0], 2000u * 132u);
  EXPECT_LT(size[0], 2000u * 132u + 8000u);  // + the XML header and the block headers
  EXPECT_LT(size[1], size[0]);               // zlib
  EXPECT_LT(size[2], size[0]);               // lz4
}

TEST_F(ExportFiles, NoParticlesRoundTrips) {
  const sim::Snapshot s = make_snapshot(0, 0.125, 10, false);
  const fs::path p = dir_ / "empty.vtp";
  render::write_particles_vtp(s, p, {});
  const auto back = render::read_particles_vtp(p);
  EXPECT_EQ(back->size(), 0u);
  EXPECT_EQ(back->time, 0.125);
  EXPECT_EQ(back->step, 10);
  EXPECT_EQ(render::inspect_vtk_file(p).points, 0);
}

// --- .pvd series ---

class ExportPvd : public ExportTest {};

TEST_F(ExportPvd, ListsEveryFileInOrderWithItsTime) {
  const std::vector<double> times = {0.0, 0.1 + 0.2, 1.0 / 3.0, 0.5 + 1e-16 * 3, 2.0 / 3.0 * 1e3};
  render::VtkExporter exporter(dir_ / "vtk", {});
  for (std::size_t i = 0; i < times.size(); ++i)
    exporter.write(make_snapshot(50, times[i], static_cast<std::int64_t>(i)));
  EXPECT_EQ(exporter.count(), times.size());

  for (const std::string series : {"particles", "gas"}) {
    const fs::path pvd = dir_ / "vtk" / (series + ".pvd");
    const std::vector<render::PvdEntry> entries = render::PvdSeries::read(pvd);
    ASSERT_EQ(entries.size(), times.size()) << series;
    for (std::size_t i = 0; i < times.size(); ++i) {
      EXPECT_EQ(bits(entries[i].time), bits(times[i])) << series << " " << i;  // round-trips
      char name[64];
      std::snprintf(name, sizeof name, "%s_%06zu.%s", series.c_str(), i,
                    series == "gas" ? "vti" : "vtp");
      EXPECT_EQ(entries[i].file, name);  // relative to the .pvd's folder
      ASSERT_TRUE(fs::is_regular_file(pvd.parent_path() / entries[i].file)) << entries[i].file;
    }
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    const auto back = render::read_particles_vtp(
        dir_ / "vtk" / render::PvdSeries::read(dir_ / "vtk" / "particles.pvd")[i].file);
    EXPECT_EQ(bits(back->time), bits(times[i]));
    EXPECT_EQ(back->step, static_cast<std::int64_t>(i));
  }

  // The text itself, strictly: declaration, the VTKFile element ParaView expects, one DataSet a
  // line, nothing after the root; no temporary files left.
  const std::string text = read_text(dir_ / "vtk" / "particles.pvd");
  EXPECT_EQ(text.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" "
                       "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <Collection>\n",
                       0),
            0u)
      << text;
  EXPECT_NE(text.find("    <DataSet timestep=\"0.30000000000000004\" group=\"\" part=\"0\" "
                      "file=\"particles_000001.vtp\"/>\n"),
            std::string::npos)
      << text;
  const std::string tail = "  </Collection>\n</VTKFile>\n";
  ASSERT_GE(text.size(), tail.size());
  EXPECT_EQ(text.substr(text.size() - tail.size()), tail);
  for (const auto& f : fs::directory_iterator(dir_ / "vtk"))
    EXPECT_NE(f.path().extension(), ".tmp") << f.path();
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "vtk"), fs::directory_iterator{}),
            2 * static_cast<long>(times.size()) + 2);
}

TEST_F(ExportPvd, SeriesRoundTripsTimesAndEscapesNames) {
  const fs::path pvd = dir_ / "s.pvd";
  render::PvdSeries series(pvd);
  const std::vector<render::PvdEntry> want = {{1e-300, "sub/a.vtp"},
                                              {1.0 / 3.0, "a&b <c> \"d\" 'e'.vtp"},
                                              {-0.0, "x.vtp"},
                                              {123456789.123456789, "y.vtp"}};
  for (const auto& e : want) series.add(e.time, e.file);
  ASSERT_EQ(series.entries().size(), want.size());
  const std::vector<render::PvdEntry> got = render::PvdSeries::read(pvd);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(bits(got[i].time), bits(want[i].time)) << i;
    EXPECT_EQ(got[i].file, want[i].file) << i;
    EXPECT_EQ(series.entries()[i].file, want[i].file) << i;
  }
  EXPECT_NE(read_text(pvd).find("file=\"a&amp;b &lt;c&gt; &quot;d&quot; &apos;e&apos;.vtp\""),
            std::string::npos);
  EXPECT_THROW(series.add(std::nan(""), "z.vtp"), std::invalid_argument);
  EXPECT_EQ(series.entries().size(), want.size());
  EXPECT_EQ(render::PvdSeries::read(pvd).size(), want.size());
}

TEST_F(ExportPvd, MalformedFilesThrowWithThePath) {
  render::PvdSeries series(dir_ / "good.pvd");
  series.add(0.5, "a.vtp");
  series.add(1.5, "b.vtp");
  const std::string good = read_text(dir_ / "good.pvd");
  const auto with = [&](const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  };
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::vector<fs::path> bad = {
      with("truncated.pvd", good.substr(0, good.size() / 2)),
      with("no_root_end.pvd", good.substr(0, good.find("</VTKFile>"))),
      with("empty.pvd", ""),
      with("not_xml.pvd", "timestep,file\n0.5,a.vtp\n"),
      with("wrong_type.pvd", replaced("type=\"Collection\"", "type=\"PolyData\"")),
      with("bad_time.pvd", replaced("timestep=\"1.5\"", "timestep=\"1.5s\"")),
      with("no_time.pvd", replaced("timestep=\"1.5\"", "")),
      with("no_file.pvd", replaced("file=\"b.vtp\"", "")),
      with("bad_child.pvd", replaced("<DataSet timestep=\"1.5\"", "<Data timestep=\"1.5\"")),
      dir_ / "missing.pvd",
  };
  for (const fs::path& p : bad) {
    SCOPED_TRACE(p.filename().string());
    expect_error_naming([&] { render::PvdSeries::read(p); }, p);
  }
  EXPECT_EQ(render::PvdSeries::read(dir_ / "good.pvd").size(), 2u);
}

TEST_F(ExportPvd, SnapshotsWithoutGasMakeNoGasSeries) {
  render::VtkExporter exporter(dir_ / "out", {render::Compression::lz4});
  exporter.write(make_snapshot(10, 0.0, 0, false));
  exporter.write(make_snapshot(10, 0.1, 1, false));
  EXPECT_EQ(render::PvdSeries::read(dir_ / "out" / "particles.pvd").size(), 2u);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "gas.pvd"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "gas_000000.vti"));
}

// --- A run killed between write and rename ---

class ExportCrash : public ExportTest {
 protected:
  // Every file a .pvd lists is complete: it reads back as the snapshot of that time.
  void expect_listed_files_complete(const fs::path& dir) {
    for (const auto& e : render::PvdSeries::read(dir / "particles.pvd"))
      EXPECT_EQ(render::read_particles_vtp(dir / e.file)->time, e.time) << e.file;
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
  // The hook sees each temporary, in the folder, in write order: both data files, then the .pvds.
  ASSERT_EQ(renamed.size(), 8u);
  EXPECT_EQ(renamed[4], out / "particles_000001.vtp.tmp");
  EXPECT_EQ(renamed[5], out / "gas_000001.vti.tmp");
  EXPECT_EQ(renamed[6], out / "particles.pvd.tmp");
  EXPECT_EQ(renamed[7], out / "gas.pvd.tmp");

  exporter.before_rename = [](const fs::path& tmp) {
    throw std::runtime_error("killed before renaming " + tmp.string());
  };
  EXPECT_THROW(exporter.write(make_snapshot(200, 0.03, 3)), std::runtime_error);
  EXPECT_EQ(exporter.count(), 2u);
  expect_same_particles(*render::read_particles_vtp(out / "particles_000000.vtp"), a);
  expect_same_particles(*render::read_particles_vtp(out / "particles_000001.vtp"), b);
  expect_same_gas(render::read_gas_vti(out / "gas_000001.vti"), b.gas);
  for (const char* series : {"particles.pvd", "gas.pvd"}) {
    const auto entries = render::PvdSeries::read(out / series);
    ASSERT_EQ(entries.size(), 2u) << series;
    EXPECT_EQ(entries[0].time, 0.01);
    EXPECT_EQ(entries[1].time, 0.02);
  }
  EXPECT_FALSE(fs::exists(out / "particles_000002.vtp"));
  EXPECT_FALSE(fs::exists(out / "gas_000002.vti"));

  // The next write takes index 2 and the series goes on.
  exporter.before_rename = nullptr;
  const sim::Snapshot c = make_snapshot(200, 0.04, 4);
  exporter.write(c);
  EXPECT_EQ(exporter.count(), 3u);
  const auto entries = render::PvdSeries::read(out / "particles.pvd");
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[2].time, 0.04);
  EXPECT_EQ(entries[2].file, "particles_000002.vtp");
  expect_same_particles(*render::read_particles_vtp(out / "particles_000002.vtp"), c);
  expect_same_gas(render::read_gas_vti(out / "gas_000002.vti"), c.gas);
  EXPECT_EQ(render::PvdSeries::read(out / "gas.pvd").size(), 3u);
  expect_listed_files_complete(out);
}

// The crash at each of the four renames of a write: the .pvd files only ever list complete files,
// and the retry leaves both series with exactly three entries.
class ExportCrashPoint : public ExportCrash, public ::testing::WithParamInterface<int> {};

TEST_P(ExportCrashPoint, ListedFilesStayCompleteAndTheRetryContinues) {
  const fs::path out = dir_ / "vtk";
  render::VtkExporter exporter(out, {render::Compression::lz4});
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
  EXPECT_EQ(render::read_particles_vtp(out / "particles_000002.vtp")->step, 4);
  expect_listed_files_complete(out);
}

INSTANTIATE_TEST_SUITE_P(ExportAtEachRename, ExportCrashPoint, ::testing::Values(0, 1, 2, 3));

// --- Bad input ---

class ExportBadInput : public ExportTest {};

TEST_F(ExportBadInput, MissingFilesThrowWithThePath) {
  const fs::path p = dir_ / "nowhere" / "particles_000000.vtp";
  expect_error_naming([&] { render::read_particles_vtp(p); }, p);
  expect_error_naming([&] { render::read_gas_vti(p); }, p);
  expect_error_naming([&] { render::inspect_vtk_file(p); }, p);
  expect_error_naming([&] { render::PvdSeries::read(p); }, p);
  expect_error_naming([&] { render::read_particles_vtp(dir_); }, dir_);  // a folder
}

TEST_F(ExportBadInput, TruncatedFilesThrowWithThePath) {
  const sim::Snapshot s = make_snapshot(300, 0.5, 5);
  for (const render::Compression c :
       {render::Compression::none, render::Compression::zlib, render::Compression::lz4}) {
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
          expect_error_naming([&] { render::read_particles_vtp(cut_file); }, cut_file);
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
  expect_error_naming([&] { render::read_particles_vtp(dir_ / "g.vti"); }, dir_ / "g.vti");
  expect_error_naming([&] { render::read_gas_vti(dir_ / "p.vtp"); }, dir_ / "p.vtp");
  expect_error_naming([&] { render::PvdSeries::read(dir_ / "p.vtp"); }, dir_ / "p.vtp");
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
