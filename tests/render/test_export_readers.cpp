// ParaView export read by others: the column and the ParaView script, VTK's own XML readers
// (ParaView's) on a series as a run writes it, and FluidBed's particle files as initial states.
#include <gtest/gtest.h>

#include "tests/render/export_test_support.h"

namespace {

using namespace export_test;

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

TEST_F(ExportVtkReaders, TheThreeDGasIsWrittenInThreeDAndReadBackAsItsDepthAverageOrASlice) {
  // A 3-D gas field of 3 x 4 x 5 cells: VTK's reader sees (4, 5, 6) points of (dx, dy, dz), the
  // cell arrays bit-exact in the gas's own numbering (i through the depth fastest), the velocity
  // with its X component; read_gas_vti gives the depth average (to round-off: 1e-15 relative) or
  // the slice asked for.
  sim::Snapshot s = make_snapshot(20, 0.01, 5);
  sim::GasField3& g = s.gas3;
  g.nx = 3, g.ny = 4, g.nz = 5, g.dx = 0.0123 / 3, g.dy = 0.1503 / 4, g.dz = 0.9001 / 5;
  const int n = g.nx * g.ny * g.nz;
  for (int c = 0; c < n; ++c) {
    g.eps.push_back(0.4 + 0.5 * std::fabs(std::sin(0.37 * c)));
    g.pressure.push_back(100.0 * std::cos(0.11 * c));
    g.ux.push_back(0.01 * c);
    g.uy.push_back(-0.02 * c);
    g.uz.push_back(1.0 + 0.03 * c);
  }
  render::write_gas_vti(s, dir_ / "gas3.vti", {});
  const auto image = read_with<vtkXMLImageDataReader>(dir_ / "gas3.vti");
  vtkImageData* out = image->GetOutput();
  ASSERT_NE(out, nullptr);
  int dims[3];
  out->GetDimensions(dims);
  EXPECT_EQ(dims[0], 4);
  EXPECT_EQ(dims[1], 5);
  EXPECT_EQ(dims[2], 6);
  double spacing[3];
  out->GetSpacing(spacing);
  EXPECT_EQ(spacing[0], g.dx);
  EXPECT_EQ(array_names(out->GetCellData()),
            (std::vector<std::string>{"eps", "pressure", "gas_velocity"}));
  const int c = (3 * g.ny + 2) * g.nx + 1;  // cell (1, 2, 3)
  EXPECT_EQ(bits(out->GetCellData()->GetArray("eps")->GetComponent(c, 0)), bits(g.eps[c]));
  EXPECT_EQ(bits(out->GetCellData()->GetArray("gas_velocity")->GetComponent(c, 0)), bits(g.ux[c]));
  const sim::GasField back = render::read_gas_vti(dir_ / "gas3.vti");
  ASSERT_EQ(back.ny, 4);
  ASSERT_EQ(back.nz, 5);
  const int c2 = 3 * g.ny + 2;
  const double mean = (g.eps[c2 * 3] + g.eps[c2 * 3 + 1] + g.eps[c2 * 3 + 2]) / 3;
  EXPECT_NEAR(back.eps[static_cast<std::size_t>(c2)], mean, 1e-15);
  EXPECT_NEAR(back.uz[static_cast<std::size_t>(c2)],
              (g.uz[c2 * 3] + g.uz[c2 * 3 + 1] + g.uz[c2 * 3 + 2]) / 3, 1e-14);
  // With a slice (output.slice_x of the run): that slice's cells, bit-exact; a slice_x past the
  // depth is the front slice.
  const sim::GasField middle = render::read_gas_vti(dir_ / "gas3.vti", 1.5 * g.dx);
  EXPECT_EQ(bits(middle.eps[static_cast<std::size_t>(c2)]), bits(g.eps[c2 * 3 + 1]));
  EXPECT_EQ(bits(middle.uy[static_cast<std::size_t>(c2)]), bits(g.uy[c2 * 3 + 1]));
  EXPECT_EQ(bits(middle.pressure[static_cast<std::size_t>(c2)]), bits(g.pressure[c2 * 3 + 1]));
  const sim::GasField front = render::read_gas_vti(dir_ / "gas3.vti", 1.0);
  EXPECT_EQ(bits(front.eps[static_cast<std::size_t>(c2)]), bits(g.eps[c2 * 3 + 2]));
}

// --- FluidBed's particle files as initial states ---

class ExportInitialState : public ExportTest {};

TEST_F(ExportInitialState, ParticleFilesReadBackAsATableInEitherFormat) {
  const sim::Snapshot s = make_snapshot(300, 0.5, 2500);
  for (const sim::ParticleFormat format : kFormats) {
    const fs::path p = dir_ / (std::string("bed") + render::particle_extension(format));
    SCOPED_TRACE(p.filename().string());
    render::write_particles(s, p, {sim::VtkCompression::zlib, format});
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

// A file's text with the first `attribute="..."` value replaced.
std::string with_attribute(const std::string& text, const std::string& attribute,
                           const std::string& value) {
  const std::string key = " " + attribute + "=\"";
  const std::size_t at = text.find(key);
  if (at == std::string::npos) return text;
  const std::size_t begin = at + key.size(), end = text.find('"', begin);
  return text.substr(0, begin) + value + text.substr(end);
}

// Crafted headers (negative or huge declared sizes) are refused with the file and the attribute
// before VTK's reader allocates or indexes with them (it crashed on NumberOfPoints="-5").
TEST_F(ExportInitialState, CraftedSizesInTheHeaderAreRefusedBeforeVtkReadsThem) {
  const sim::Snapshot s = make_snapshot(50, 0.5, 5);
  render::write_particles(s, dir_ / "bed.vtu",
                          {sim::VtkCompression::none, sim::ParticleFormat::vtu});
  render::write_gas_vti(s, dir_ / "gas.vti", {});
  const auto text_of = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  };
  const std::string vtu = text_of(dir_ / "bed.vtu"), vti = text_of(dir_ / "gas.vti");
  struct Craft {
    const char* name;
    const std::string* text;
    const char* attribute;
    const char* value;
  };
  for (const Craft& c : {Craft{"negative.vtu", &vtu, "NumberOfPoints", "-5"},
                         Craft{"huge.vtu", &vtu, "NumberOfPoints", "900000000000"},
                         Craft{"words.vtu", &vtu, "NumberOfCells", "many"},
                         Craft{"components.vtu", &vtu, "NumberOfComponents", "100000000"},
                         Craft{"extent.vti", &vti, "WholeExtent", "0 1 0 -40 0 6"},
                         Craft{"hugeextent.vti", &vti, "WholeExtent", "0 1 0 99999 0 99999"}}) {
    SCOPED_TRACE(c.name);
    const std::string crafted = with_attribute(*c.text, c.attribute, c.value);
    ASSERT_NE(crafted, *c.text);
    const fs::path p = dir_ / c.name;
    std::ofstream(p, std::ios::binary) << crafted;
    const std::string what = std::string(c.attribute) + "=\"" + c.value + "\"";
    if (p.extension() == ".vtu") {
      expect_error_saying([&] { render::read_particles_vtk(p); }, p, what);
      expect_error_saying([&] { render::read_particles_snapshot(p); }, p, what);
    } else {
      expect_error_saying([&] { render::read_gas_vti(p); }, p, what);
    }
    expect_error_saying([&] { render::inspect_vtk_file(p); }, p, what);
  }
  // The untouched files still read.
  EXPECT_EQ(render::read_particles_vtk(dir_ / "bed.vtu").size(), 50u);
  EXPECT_EQ(render::read_gas_vti(dir_ / "gas.vti").ny, s.gas.ny);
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
