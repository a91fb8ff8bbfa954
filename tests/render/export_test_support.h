// Helpers of the ParaView export tests (test_export*.cpp): a snapshot with a distinct value in
// every slot, field-by-field comparisons, file helpers, and a fixture with a fresh folder per test.
#pragma once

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

namespace export_test {

namespace fs = std::filesystem;

// A snapshot with a distinct value in every slot (so a swapped array or an off-by-one shows):
// n particles in two tracer groups and, if gas, a 15 x 100 gas field. A few particles carry
// values that only survive a bit-exact path (NaN, -0, a subnormal, infinity, DBL_MAX).
inline sim::Snapshot make_snapshot(std::size_t n, double time, std::int64_t step, bool gas = true) {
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

inline std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Bit-for-bit equal (NaN payloads and the sign of zero included); reports the first difference.
inline void expect_bits(const std::vector<double>& got, const std::vector<double>& want,
                        const char* what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < want.size(); ++i)
    if (bits(got[i]) != bits(want[i])) {
      ADD_FAILURE() << what << "[" << i << "]: got " << got[i] << ", want " << want[i];
      return;
    }
}

inline void expect_same_particles(const sim::Snapshot& got, const sim::Snapshot& want) {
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

inline void expect_same_gas(const sim::GasField& got, const sim::GasField& want) {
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

inline const render::VtkArrayInfo* find_array(const render::VtkFileInfo& info,
                                              const std::string& where, const std::string& name) {
  for (const auto& a : info.arrays)
    if (a.where == where && a.name == name) return &a;
  return nullptr;
}

inline void expect_array(const render::VtkFileInfo& info, const std::string& where,
                         const std::string& name, const std::string& type, int components,
                         std::int64_t tuples) {
  const render::VtkArrayInfo* a = find_array(info, where, name);
  ASSERT_NE(a, nullptr) << where << " array " << name << " missing";
  EXPECT_EQ(a->type, type) << name;
  EXPECT_EQ(a->components, components) << name;
  EXPECT_EQ(a->tuples, tuples) << name;
}

// Several arrays of one place ("point", "cell", "field"), each {name, type, components}, all of
// `tuples` tuples.
struct ArrayShape {
  const char* name;
  const char* type;
  int components;
};
inline void expect_arrays(const render::VtkFileInfo& info, const std::string& where,
                          std::initializer_list<ArrayShape> arrays, std::int64_t tuples) {
  for (const ArrayShape& a : arrays)
    expect_array(info, where, a.name, a.type, a.components, tuples);
}

// The field data every file carries, checked exactly.
inline void expect_field_data(const render::VtkFileInfo& info, const sim::Snapshot& s) {
  const auto value = [&](const char* name) -> std::vector<double> {
    const render::VtkArrayInfo* a = find_array(info, "field", name);
    return a ? a->values : std::vector<double>{};
  };
  expect_arrays(info, "field",
                {{"time", "Float64", 1},
                 {"step", "Int64", 1},
                 {"angle_deg", "Float64", 1},
                 {"inlet_velocity", "Float64", 1},
                 {"box", "Float64", 3},
                 {"gravity", "Float64", 3},
                 {"time_since_gas_on", "Float64", 1}},
                1);
  expect_bits(value("time"), {render::written_time(s)}, "time");
  expect_bits(value("step"), {static_cast<double>(s.step)}, "step");
  expect_bits(value("angle_deg"), {s.angle_deg}, "angle_deg");
  expect_bits(value("inlet_velocity"), {s.inlet_velocity}, "inlet_velocity");
  expect_bits(value("box"), {s.box.lx, s.box.ly, s.box.lz}, "box");
  expect_bits(value("gravity"), {s.gravity.x, s.gravity.y, s.gravity.z}, "gravity");
  expect_bits(value("time_since_gas_on"), {s.time_since_gas_on}, "time_since_gas_on");
}

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The XML header of a VTK file with appended data (everything before the raw bytes).
inline std::string xml_header(const fs::path& p) {
  const std::string text = read_text(p);
  return text.substr(0, text.find("<AppendedData"));
}

inline void truncate_copy(const fs::path& from, const fs::path& to, std::size_t bytes) {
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

inline std::string compression_name(const ::testing::TestParamInfo<sim::VtkCompression>& p) {
  switch (p.param) {
    case sim::VtkCompression::none:
      return "none";
    case sim::VtkCompression::zlib:
      return "zlib";
    case sim::VtkCompression::lz4:
      return "lz4";
  }
  return "unknown";
}

// Both particle formats.
inline constexpr sim::ParticleFormat kFormats[] = {sim::ParticleFormat::vtu,
                                                   sim::ParticleFormat::vtp};

}  // namespace export_test
