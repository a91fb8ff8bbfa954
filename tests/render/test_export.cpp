// ParaView export: .vtu / .vtp / .vti round trips through VTK's XML readers, the .pvd series and
// its step * dt times, the column and the ParaView script, FluidBed's particle files read back as
// initial states, a run killed between write and rename, and damaged or missing files.
#include "sim/case.h"
#include "sim/initial_state.h"
#include "sim/snapshot.h"
#include "sim/step.h"

#include "render/vtk_export.h"

#include <gtest/gtest.h>

// VTK's own readers check the files in ExportVtkReaders (ParaView reads with them).
#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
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
  s.gravity = {0.0, 9.81 * std::sin(0.2), -9.81 * std::cos(0.2)};
  // With gas, `time` is the users' clock (since gas-on, the .pvd time) and the pour took 0.25 s
  // before it: Snapshot::time, the clock since pouring, runs ahead.
  s.time_since_gas_on = gas ? time : -1.0;
  if (gas) s.time = time + 0.25;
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
  EXPECT_EQ(bits(got.gravity.x), bits(want.gravity.x));
  EXPECT_EQ(bits(got.gravity.y), bits(want.gravity.y));
  EXPECT_EQ(bits(got.gravity.z), bits(want.gravity.z));
  EXPECT_EQ(bits(got.time_since_gas_on), bits(want.time_since_gas_on));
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
  expect_array(info, "field", "gravity", "Float64", 3, 1);
  expect_array(info, "field", "time_since_gas_on", "Float64", 1, 1);
  expect_bits(value("time"), {render::written_time(s)}, "time");
  expect_bits(value("step"), {static_cast<double>(s.step)}, "step");
  expect_bits(value("angle_deg"), {s.angle_deg}, "angle_deg");
  expect_bits(value("inlet_velocity"), {s.inlet_velocity}, "inlet_velocity");
  expect_bits(value("box"), {s.box.lx, s.box.ly, s.box.lz}, "box");
  expect_bits(value("gravity"), {s.gravity.x, s.gravity.y, s.gravity.z}, "gravity");
  expect_bits(value("time_since_gas_on"), {s.time_since_gas_on}, "time_since_gas_on");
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

constexpr sim::ParticleFormat kFormats[] = {sim::ParticleFormat::vtu, sim::ParticleFormat::vtp};

TEST_P(ExportRoundTrip, ParticlesReadBackBitExact) {
  const sim::Snapshot s = make_snapshot(300, 1.25 + 1e-15, 6250);
  for (const sim::ParticleFormat format : kFormats) {
    const fs::path p = dir_ / (std::string("p") + render::particle_extension(format));
    SCOPED_TRACE(p.filename().string());
    render::write_particles(s, p, {GetParam(), format});
    const auto back = render::read_particles_snapshot(p);
    ASSERT_NE(back, nullptr);
    expect_same_particles(*back, s);
    EXPECT_EQ(back->diagnostics.step, 0);  // diagnostics left default
    EXPECT_EQ(back->diagnostics.kinetic_energy, 0.0);
    EXPECT_FALSE(fs::exists(p.string() + ".tmp"));
  }
}

// A particle file of make_snapshot(300, ...) as inspect_vtk_file sees it, in either format.
void expect_particle_file(const fs::path& p, const sim::Snapshot& s, const char* data_type,
                          render::Compression compression) {
  const render::VtkFileInfo info = render::inspect_vtk_file(p);
  EXPECT_EQ(info.data_type, data_type);
  EXPECT_EQ(info.points, 300);
  EXPECT_EQ(info.cells, 300);  // one vertex cell per particle, nothing else
  EXPECT_EQ(info.vertex_cells, 300);
  ASSERT_EQ(info.arrays.size(), 6u + 7u);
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
  const char* compressor = compression == render::Compression::zlib  ? "vtkZLibDataCompressor"
                           : compression == render::Compression::lz4 ? "vtkLZ4DataCompressor"
                                                                     : nullptr;
  if (compressor)
    EXPECT_NE(header.find(std::string("compressor=\"") + compressor + "\""), std::string::npos)
        << header;
  else
    EXPECT_EQ(header.find("compressor="), std::string::npos) << header;
}

TEST_P(ExportRoundTrip, ParticleFileHasTheArraysParaViewShows) {
  const sim::Snapshot s = make_snapshot(300, 0.5, 2500);
  for (const sim::ParticleFormat format : kFormats) {
    const fs::path p = dir_ / (std::string("p") + render::particle_extension(format));
    SCOPED_TRACE(p.filename().string());
    render::write_particles(s, p, {GetParam(), format});
    expect_particle_file(p, s, format == sim::ParticleFormat::vtu ? "UnstructuredGrid" : "PolyData",
                         GetParam());
  }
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
  ASSERT_EQ(info.arrays.size(), 4u + 7u);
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
  const auto back = render::read_particles_snapshot(p);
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
                    series == "gas" ? "vti" : "vtu");
      EXPECT_EQ(entries[i].file, name);  // relative to the .pvd's folder
      ASSERT_TRUE(fs::is_regular_file(pvd.parent_path() / entries[i].file)) << entries[i].file;
    }
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    const auto back = render::read_particles_snapshot(
        dir_ / "vtk" / render::PvdSeries::read(dir_ / "vtk" / "particles.pvd")[i].file);
    EXPECT_EQ(bits(back->time_since_gas_on), bits(times[i]));  // the .pvd's clock
    EXPECT_EQ(bits(back->time), bits(times[i] + 0.25));        // the pour's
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
                      "file=\"particles_000001.vtu\"/>\n"),
            std::string::npos)
      << text;
  const std::string tail = "  </Collection>\n</VTKFile>\n";
  ASSERT_GE(text.size(), tail.size());
  EXPECT_EQ(text.substr(text.size() - tail.size()), tail);
  for (const auto& f : fs::directory_iterator(dir_ / "vtk"))
    EXPECT_NE(f.path().extension(), ".tmp") << f.path();
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "vtk"), fs::directory_iterator{}),
            2 * static_cast<long>(times.size()) + 2 + 2);  // + column.vtp, open_in_paraview.py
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

// --- .vtu pieces (a .pvtu's parts, later) ---

class ExportPieces : public ExportTest {};

TEST_F(ExportPieces, APieceHoldsItsRangeAndTheWholeSnapshotsFieldData) {
  const sim::Snapshot s = make_snapshot(300, 0.5, 2500);
  const fs::path p = dir_ / "piece.vtu";
  render::write_particles_vtu_piece(s, 100, 250, p, {});
  const auto back = render::read_particles_snapshot(p);
  ASSERT_EQ(back->size(), 150u);
  for (std::size_t i = 0; i < 150; ++i) {
    EXPECT_EQ(bits(back->x[i]), bits(s.x[100 + i])) << i;
    EXPECT_EQ(bits(back->wz[i]), bits(s.wz[100 + i])) << i;
    EXPECT_EQ(back->group[i], s.group[100 + i]) << i;
  }
  EXPECT_EQ(back->step, s.step);
  EXPECT_EQ(bits(back->box.ly), bits(s.box.ly));
  const render::VtkFileInfo info = render::inspect_vtk_file(p);
  const render::VtkArrayInfo* id = find_array(info, "point", "id");
  ASSERT_NE(id, nullptr);
  EXPECT_EQ(id->values.front(), 100.0);  // the ids of the whole snapshot
  EXPECT_EQ(id->values.back(), 249.0);

  render::write_particles_vtu_piece(s, 300, 300, dir_ / "none.vtu", {});  // an empty piece
  EXPECT_EQ(render::read_particles_snapshot(dir_ / "none.vtu")->size(), 0u);
  EXPECT_THROW(render::write_particles_vtu_piece(s, 200, 301, dir_ / "bad.vtu", {}),
               std::invalid_argument);
  EXPECT_THROW(render::write_particles_vtu_piece(s, 201, 200, dir_ / "bad.vtu", {}),
               std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir_ / "bad.vtu"));
}

// --- Times: step * dt, not the running sum ---

TEST_F(ExportPvd, TimesAreStepTimesDtWithoutTheSummationDrift) {
  const double dt = 2e-4;  // the paper's step
  render::VtkExporter exporter(dir_ / "vtk", {render::Compression::none});
  double time = 0;  // as sim::step accumulates it
  int drifted = 0;
  std::vector<std::int64_t> steps;
  for (std::int64_t k = 0; k <= 8000; ++k) {
    if (k % 400 == 0) {
      sim::Snapshot s = make_snapshot(5, time, k, k >= 4000);
      s.dt = dt;
      s.time = time;  // the running sum
      // As take_snapshot makes it ((step - gas-on step) * dt; here the gas went on at step 0).
      if (k >= 4000) s.time_since_gas_on = static_cast<double>(k) * dt;
      exporter.write(s);
      steps.push_back(k);
      drifted += time != static_cast<double>(k) * dt ? 1 : 0;
    }
    time += dt;
  }
  EXPECT_GT(drifted, 0) << "the running sum happens to be exact: the test shows nothing";

  const auto format = [](double t) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, t);
    return std::string(buf, r.ptr);
  };
  const std::string text = read_text(dir_ / "vtk" / "particles.pvd");
  const auto entries = render::PvdSeries::read(dir_ / "vtk" / "particles.pvd");
  ASSERT_EQ(entries.size(), steps.size());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const double want = static_cast<double>(steps[i]) * dt;
    EXPECT_NE(text.find("timestep=\"" + format(want) + "\""), std::string::npos)
        << "step " << steps[i] << ": no timestep=\"" << format(want) << "\" in\n"
        << text;
    EXPECT_EQ(bits(entries[i].time), bits(want)) << steps[i];
    // The field data agrees with the .pvd.
    const auto back = render::read_particles_snapshot(dir_ / "vtk" / entries[i].file);
    EXPECT_EQ(bits(back->time), bits(want)) << steps[i];
  }
  EXPECT_EQ(text.find("1.5199999999998"), std::string::npos) << text;
  EXPECT_NE(text.find("timestep=\"1.52\""), std::string::npos) << text;  // step 7600
  for (const auto& e : render::PvdSeries::read(dir_ / "vtk" / "gas.pvd"))
    EXPECT_EQ(bits(e.time), bits(std::round(e.time / dt) * dt)) << e.file;
}

// --- The column and the ParaView script ---

class ExportParaView : public ExportTest {};

TEST_F(ExportParaView, TheColumnIsTheBoxWithTheDistributorMarked) {
  const sim::Box box{0.0123, 0.1503, 0.9001};
  render::write_column_vtp(box, dir_ / "column.vtp", {});
  const render::VtkFileInfo info = render::inspect_vtk_file(dir_ / "column.vtp");
  EXPECT_EQ(info.data_type, "PolyData");
  EXPECT_EQ(info.points, 8);
  EXPECT_EQ(info.cells, 13);  // 12 edges and the distributor
  const render::VtkArrayInfo* part = find_array(info, "cell", "part");
  ASSERT_NE(part, nullptr);
  std::vector<double> want(12, 0.0);
  want.push_back(1.0);
  EXPECT_EQ(part->values, want);
  expect_bits(find_array(info, "field", "box")->values, {box.lx, box.ly, box.lz}, "box");
  EXPECT_THROW(render::write_column_vtp({0.0, 1.0, 1.0}, dir_ / "flat.vtp", {}),
               std::invalid_argument);
}

TEST_F(ExportParaView, TheExporterWritesTheColumnAndTheScriptOnce) {
  render::VtkExporter exporter(dir_ / "vtk", {});
  exporter.write(make_snapshot(10, 0.0, 0, false));
  const auto written = fs::last_write_time(dir_ / "vtk" / "column.vtp");
  fs::remove(dir_ / "vtk" / "open_in_paraview.py");
  exporter.write(make_snapshot(10, 0.1, 1, false));
  EXPECT_EQ(fs::last_write_time(dir_ / "vtk" / "column.vtp"), written);
  EXPECT_FALSE(fs::exists(dir_ / "vtk" / "open_in_paraview.py"));  // not written again
}

TEST_F(ExportParaView, TheScriptParsesAsPythonAndOpensTheSeries) {
  const fs::path script = dir_ / "open_in_paraview.py";
  render::write_paraview_script(script);
  const std::string text = read_text(script);
  EXPECT_EQ(text, render::paraview_script());
  for (const char* needed :
       {"from paraview.simple import", "OpenDataFile", "\"particles.pvd\"", "\"gas.pvd\"",
        "\"column.vtp\"", "\"Point Gaussian\"", "\"ShaderPreset\", \"Sphere\"",
        "\"SetScaleArray\", [\"POINTS\", \"radius\"]", "\"ScaleByArray\", 1",
        "\"GaussianRadius\", 1.0", "Render("})
    EXPECT_NE(text.find(needed), std::string::npos) << needed;
  if (std::system("command -v python3 > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3 not installed: the script's syntax is not checked";
  const std::string command =
      "python3 -c \"import ast,sys; ast.parse(open(sys.argv[1]).read())\" '" + script.string() +
      "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
}

// --- VTK's own XML readers (ParaView's) on a series as a run writes it ---

class ExportVtkReaders : public ExportTest {};

template <class Reader>
vtkSmartPointer<Reader> read_with(const fs::path& p) {
  auto r = vtkSmartPointer<Reader>::New();
  EXPECT_TRUE(r->CanReadFile(p.c_str())) << p;
  r->SetFileName(p.c_str());
  r->Update();
  EXPECT_EQ(r->GetErrorCode(), 0) << p;
  return r;
}

std::vector<std::string> array_names(vtkFieldData* fd) {
  std::vector<std::string> names;
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i) names.emplace_back(fd->GetArrayName(i));
  return names;
}

TEST_F(ExportVtkReaders, ReadEveryFileOfASeries) {
  const fs::path out = dir_ / "vtk";
  render::VtkExporter exporter(out, {});
  sim::Snapshot a = make_snapshot(120, 0.0, 0, false), b = make_snapshot(120, 0.0, 250);
  a.dt = b.dt = 2e-4;
  b.time_since_gas_on = 0.01;
  exporter.write(a);
  exporter.write(b);

  const auto grid = read_with<vtkXMLUnstructuredGridReader>(out / "particles_000001.vtu");
  vtkUnstructuredGrid* u = grid->GetOutput();
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->GetNumberOfPoints(), 120);
  EXPECT_EQ(u->GetNumberOfCells(), 120);
  for (vtkIdType c = 0; c < u->GetNumberOfCells(); ++c) {
    ASSERT_EQ(u->GetCellType(c), VTK_VERTEX) << c;
    ASSERT_EQ(u->GetCell(c)->GetPointId(0), c) << c;
  }
  EXPECT_EQ(
      array_names(u->GetPointData()),
      (std::vector<std::string>{"id", "group", "radius", "velocity", "angular_velocity", "force"}));
  EXPECT_EQ(array_names(u->GetFieldData()),
            (std::vector<std::string>{"time", "step", "angle_deg", "inlet_velocity", "box",
                                      "gravity", "time_since_gas_on"}));
  double xyz[3];
  u->GetPoint(17, xyz);
  EXPECT_EQ(bits(xyz[0]), bits(b.x[17]));
  EXPECT_EQ(bits(xyz[2]), bits(b.z[17]));
  EXPECT_EQ(bits(u->GetPointData()->GetArray("radius")->GetComponent(17, 0)), bits(b.radius[17]));
  EXPECT_EQ(u->GetPointData()->GetArray("group")->GetComponent(3, 0), b.group[3]);
  EXPECT_EQ(bits(u->GetPointData()->GetArray("angular_velocity")->GetComponent(5, 1)),
            bits(b.wy[5]));
  EXPECT_EQ(u->GetFieldData()->GetArray("time")->GetComponent(0, 0), 250 * 2e-4);
  EXPECT_EQ(bits(u->GetFieldData()->GetArray("gravity")->GetComponent(0, 2)), bits(b.gravity.z));
  EXPECT_EQ(u->GetFieldData()->GetArray("time_since_gas_on")->GetComponent(0, 0), 0.01);
  const auto first = read_with<vtkXMLUnstructuredGridReader>(out / "particles_000000.vtu");
  EXPECT_EQ(first->GetOutput()->GetFieldData()->GetArray("time_since_gas_on")->GetComponent(0, 0),
            -1.0);  // before the gas

  const auto image = read_with<vtkXMLImageDataReader>(out / "gas_000001.vti");
  vtkImageData* g = image->GetOutput();
  ASSERT_NE(g, nullptr);
  int dims[3];
  g->GetDimensions(dims);
  EXPECT_EQ(dims[0], 2);
  EXPECT_EQ(dims[1], 16);
  EXPECT_EQ(dims[2], 101);
  EXPECT_EQ(g->GetNumberOfCells(), 1500);
  EXPECT_EQ(g->GetNumberOfPoints(), 2 * 16 * 101);
  EXPECT_EQ(array_names(g->GetCellData()),
            (std::vector<std::string>{"eps", "pressure", "gas_velocity", "drag"}));
  EXPECT_EQ(bits(g->GetCellData()->GetArray("eps")->GetComponent(7 + 15 * 42, 0)),
            bits(b.gas.eps[7 + 15 * 42]));
  EXPECT_EQ(bits(g->GetFieldData()->GetArray("gravity")->GetComponent(0, 1)), bits(b.gravity.y));
  EXPECT_EQ(g->GetFieldData()->GetArray("time_since_gas_on")->GetComponent(0, 0), 0.01);

  const auto column = read_with<vtkXMLPolyDataReader>(out / "column.vtp");
  vtkPolyData* c = column->GetOutput();
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->GetNumberOfPoints(), 8);
  EXPECT_EQ(c->GetNumberOfLines(), 12);
  EXPECT_EQ(c->GetNumberOfPolys(), 1);
  double bounds[6];
  c->GetBounds(bounds);
  EXPECT_EQ(bounds[0], 0.0);
  EXPECT_EQ(bounds[1], b.box.lx);
  EXPECT_EQ(bounds[3], b.box.ly);
  EXPECT_EQ(bounds[5], b.box.lz);
  vtkCell* distributor = c->GetCell(12);  // after the 12 lines
  ASSERT_EQ(distributor->GetNumberOfPoints(), 4);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(c->GetPoint(distributor->GetPointId(i))[2], 0.0) << i;
  EXPECT_EQ(c->GetCellData()->GetArray("part")->GetComponent(12, 0), 1.0);

  // And the old format still reads with its reader.
  render::write_particles_vtp(b, dir_ / "old.vtp", {});
  const auto poly = read_with<vtkXMLPolyDataReader>(dir_ / "old.vtp");
  EXPECT_EQ(poly->GetOutput()->GetNumberOfVerts(), 120);
  EXPECT_EQ(array_names(poly->GetOutput()->GetPointData()).size(), 6u);
}

// --- FluidBed's particle files as initial states ---

class ExportInitialState : public ExportTest {};

TEST_F(ExportInitialState, ParticleFilesReadBackAsATableInEitherFormat) {
  const sim::Snapshot s = make_snapshot(300, 0.5, 2500);
  for (const sim::ParticleFormat format : kFormats) {
    const fs::path p = dir_ / (std::string("bed") + render::particle_extension(format));
    SCOPED_TRACE(p.filename().string());
    render::write_particles(s, p, {render::Compression::zlib, format});
    const sim::ParticleTable t = render::read_particles_vtk(p);
    ASSERT_EQ(t.size(), 300u);
    EXPECT_EQ(t.source, p.string());
    for (std::size_t i = 0; i < 300; ++i) {
      ASSERT_EQ(t.id[i], static_cast<std::int64_t>(i));
      ASSERT_EQ(t.row[i], i);
      ASSERT_EQ(t.group[i], s.group[i]);
    }
    // Written as Float64: every position and velocity exactly.
    expect_bits(t.x, s.x, "x");
    expect_bits(t.y, s.y, "y");
    expect_bits(t.z, s.z, "z");
    expect_bits(t.vx, s.vx, "vx");
    expect_bits(t.vy, s.vy, "vy");
    expect_bits(t.vz, s.vz, "vz");
    expect_bits(t.wx, s.wx, "wx");
    expect_bits(t.wy, s.wy, "wy");
    expect_bits(t.wz, s.wz, "wz");
    expect_bits(t.radius, s.radius, "radius");
  }
}

// A .vtu written by VTK itself with only the given point arrays (one component each).
void write_foreign_vtu(const fs::path& p, const std::vector<std::string>& arrays) {
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 4; ++i) points->InsertNextPoint(0.001 * i, 0.01, 0.02);
  grid->SetPoints(points);
  for (vtkIdType i = 0; i < 4; ++i) grid->InsertNextCell(VTK_VERTEX, 1, &i);
  for (const std::string& name : arrays) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfComponents(name == "velocity" || name == "v" ? 3 : 1);
    a->SetNumberOfTuples(4);
    a->Fill(1.0);
    grid->GetPointData()->AddArray(a);
  }
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetInputData(grid);
  w->SetFileName(p.c_str());
  ASSERT_EQ(w->Write(), 1);
}

// f() must throw a std::runtime_error naming path and holding what.
template <class F>
void expect_error_saying(F&& f, const fs::path& path, const std::string& what) {
  try {
    f();
    ADD_FAILURE() << "no exception for " << path;
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path.string()), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << "no \"" << what << "\" in: " << m;
  }
}

TEST_F(ExportInitialState, MissingArraysAndOtherFilesAreNamed) {
  const fs::path liggghts = dir_ / "liggghts.vtu";
  write_foreign_vtu(liggghts, {"v", "radius", "type"});
  expect_error_saying([&] { render::read_particles_vtk(liggghts); }, liggghts,
                      "not a FluidBed particle file: no point arrays 'id' and 'group' (its "
                      "point arrays: v, radius, type;");
  const fs::path partial = dir_ / "partial.vtu";
  write_foreign_vtu(partial, {"id", "group", "radius", "velocity"});
  expect_error_saying([&] { render::read_particles_vtk(partial); }, partial,
                      "no point array 'angular_velocity'");
  const sim::Snapshot s = make_snapshot(30, 0.5, 5);
  render::write_gas_vti(s, dir_ / "g.vti", {});
  expect_error_saying([&] { render::read_particles_vtk(dir_ / "g.vti"); }, dir_ / "g.vti",
                      "not a VTK XML UnstructuredGrid (.vtu) or PolyData (.vtp) file");
  expect_error_saying([&] { render::read_particles_vtk(dir_ / "none.vtu"); }, dir_ / "none.vtu",
                      "no such file");
}

TEST_F(ExportInitialState, APouredBedStartsAgainFromItsVtu) {
  const sim::Case setup = sim::load_case_string(
      "[column]\nwidth = 0.04\nheight = 0.2\n[particles]\ncount = 300\n", {"numerics.threads=1"});
  sim::State poured = sim::make_state(setup);
  sim::pour(poured, setup);
  const auto snapshot = sim::take_snapshot(poured);
  const fs::path p = dir_ / "poured.vtu";
  render::write_particles_vtu(*snapshot, p, {});

  sim::State s = sim::make_state(setup);
  sim::place_particles(s, setup, render::read_particles_vtk(p));
  const auto again = sim::take_snapshot(s);
  ASSERT_EQ(again->size(), snapshot->size());
  expect_bits(again->x, snapshot->x, "x");
  expect_bits(again->y, snapshot->y, "y");
  expect_bits(again->z, snapshot->z, "z");
  EXPECT_EQ(again->group, snapshot->group);
  sim::step(s);  // and it runs
  EXPECT_EQ(s.step, 1);
}

}  // namespace
