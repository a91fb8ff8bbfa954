// ParaView export: Snapshot -> .vtu / .vtp / .vti through VTK's XML writers, the column geometry
// and the ParaView script, the readers back, and the hand-written .pvd collections.
//
// --- Helpers: errors, atomic rename, writer settings ---
// --- Particles (.vtu, .vtp) ---
// --- Gas (.vti) ---
// --- Column (.vtp) and the ParaView script ---
// --- Reading back ---
// --- .pvd series ---
// --- VtkExporter ---
#include "render/vtk_export.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <numeric>
#include <stdexcept>
#include <system_error>

namespace render {

namespace {

namespace fs = std::filesystem;
using Hook = std::function<void(const fs::path&)>;

// --- Helpers: errors, atomic rename, writer settings ---

// Collects the messages of VTK's error macro on some objects (instead of printing them) from the
// time it is made: the first line after "Class (0x...): " of each, joined by "; ". The text belongs
// to the command, so an observer that outlives this object never writes to freed memory.
class VtkErrors {
 public:
  explicit VtkErrors(std::initializer_list<vtkObject*> objects) : text_(new std::string) {
    callback_->SetClientData(text_);
    callback_->SetClientDataDeleteCallback([](void* t) { delete static_cast<std::string*>(t); });
    callback_->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
      auto* text = static_cast<std::string*>(client);
      std::string m = call ? static_cast<const char*>(call) : "";
      // "ERROR: In file, line N\nClass (0x...): message\n\n"
      if (const auto nl = m.find('\n'); nl != std::string::npos) m.erase(0, nl + 1);
      if (const auto colon = m.find("): "); colon != std::string::npos) m.erase(0, colon + 3);
      if (const auto nl = m.find('\n'); nl != std::string::npos) m.erase(nl);  // a dump may follow
      if (!text->empty()) *text += "; ";
      *text += m;
    });
    for (vtkObject* o : objects)
      if (o) o->AddObserver(vtkCommand::ErrorEvent, callback_);
  }
  vtkCommand* command() { return callback_; }
  bool any() const { return !text_->empty(); }
  const std::string& text() const { return *text_; }

 private:
  std::string* text_;  // owned by callback_
  vtkNew<vtkCallbackCommand> callback_;
};

fs::path temporary_for(const fs::path& path) { return fs::path(path.string() + ".tmp"); }

// The last step of every write: the hook, then rename tmp over path. On a throw the temporary is
// removed (a real crash would leave it; it is never listed and the next write replaces it).
void commit(const fs::path& tmp, const fs::path& path, const Hook& hook) {
  try {
    if (hook) hook(tmp);
    fs::rename(tmp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

// text as the whole of path, through a temporary and commit().
void write_text(const fs::path& path, const std::string& text, const Hook& hook) {
  const fs::path tmp = temporary_for(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write " + path.string() + " (disk full or not writable?)");
    }
  }
  commit(tmp, path, hook);
}

void configure(vtkXMLWriter* w, const ExportOptions& o) {
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();  // raw binary after <AppendedData>, no base64
  w->SetHeaderTypeToUInt64();
  switch (o.compression) {
    case Compression::none:
      w->SetCompressorTypeToNone();
      break;
    case Compression::zlib:
      w->SetCompressorTypeToZLib();
      w->SetCompressionLevel(1);  // level 5 costs ~15% more time for ~2% less size (toolchain.md)
      break;
    case Compression::lz4:
      w->SetCompressorTypeToLZ4();
      break;
  }
}

void run_writer(vtkXMLWriter* w, const fs::path& path, const Hook& hook) {
  const fs::path tmp = temporary_for(path);
  VtkErrors errors({w});
  VtkErrors pipeline({w->GetExecutive()});  // "... returned failure for request", kept quiet
  w->SetFileName(tmp.c_str());
  const int ok = w->Write();
  if (!ok || w->GetErrorCode() != 0 || errors.any()) {
    std::error_code ec;
    fs::remove(tmp, ec);
    const std::string why = errors.any() ? errors.text()
                            : pipeline.any()
                                ? pipeline.text()
                                : vtkErrorCode::GetStringFromErrorCode(w->GetErrorCode());
    throw std::runtime_error("cannot write " + path.string() + ": " + why);
  }
  commit(tmp, path, hook);
}

[[noreturn]] void bad_snapshot(const fs::path& path, const std::string& what) {
  throw std::invalid_argument("cannot write " + path.string() + ": " + what);
}

constexpr std::size_t kAll = static_cast<std::size_t>(-1);

// Entries [first, last) of v (all of it by default).
vtkSmartPointer<vtkDoubleArray> scalar_array(const char* name, const std::vector<double>& v,
                                             std::size_t first = 0, std::size_t last = kAll) {
  last = std::min(last, v.size());
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(1);
  a->SetNumberOfTuples(static_cast<vtkIdType>(last - first));
  std::copy(v.begin() + static_cast<std::ptrdiff_t>(first),
            v.begin() + static_cast<std::ptrdiff_t>(last), a->GetPointer(0));
  return a;
}

// Three per-particle (or per-cell) vectors interleaved as one 3-component array, entries
// [first, last) (all by default).
vtkSmartPointer<vtkDoubleArray> vector_array(const char* name, const std::vector<double>& a,
                                             const std::vector<double>& b,
                                             const std::vector<double>& c, std::size_t first = 0,
                                             std::size_t last = kAll) {
  last = std::min(last, a.size());
  auto v = vtkSmartPointer<vtkDoubleArray>::New();
  v->SetName(name);
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(static_cast<vtkIdType>(last - first));
  double* p = v->GetPointer(0);
  for (std::size_t i = first; i < last; ++i, p += 3) {
    p[0] = a[i];
    p[1] = b[i];
    p[2] = c[i];
  }
  return v;
}

vtkSmartPointer<vtkDoubleArray> single_value(const char* name, double x) {
  return scalar_array(name, std::vector<double>{x});
}

void add_field_data(vtkDataObject* d, const sim::Snapshot& s) {
  vtkFieldData* f = d->GetFieldData();
  f->AddArray(single_value("time", written_time(s)));
  vtkNew<vtkTypeInt64Array> step;
  step->SetName("step");
  step->SetNumberOfValues(1);
  step->SetValue(0, s.step);
  f->AddArray(step);
  f->AddArray(single_value("angle_deg", s.angle_deg));
  f->AddArray(single_value("inlet_velocity", s.inlet_velocity));
  vtkNew<vtkDoubleArray> box;
  box->SetName("box");
  box->SetNumberOfComponents(3);
  box->InsertNextTuple3(s.box.lx, s.box.ly, s.box.lz);
  f->AddArray(box);
  vtkNew<vtkDoubleArray> gravity;
  gravity->SetName("gravity");
  gravity->SetNumberOfComponents(3);
  gravity->InsertNextTuple3(s.gravity.x, s.gravity.y, s.gravity.z);
  f->AddArray(gravity);
  f->AddArray(single_value("time_since_gas_on", s.time_since_gas_on));
}

// --- Particles (.vtu, .vtp) ---

void check_particles(const sim::Snapshot& s, const fs::path& path) {
  const std::size_t n = s.size();
  const std::vector<double>* arrays[] = {&s.y,  &s.z,  &s.vx, &s.vy, &s.vz, &s.wx,
                                         &s.wy, &s.wz, &s.fx, &s.fy, &s.fz, &s.radius};
  for (const auto* a : arrays)
    if (a->size() != n) bad_snapshot(path, "particle arrays of different lengths");
  if (s.group.size() != n) bad_snapshot(path, "particle arrays of different lengths");
}

// Particles [first, last) of s onto d: points, point arrays and field data. Returns their vertex
// cells (offsets 0..n, connectivity 0..n-1) for the caller's kind of data set.
vtkSmartPointer<vtkCellArray> fill_particles(vtkPointSet* d, const sim::Snapshot& s,
                                             std::size_t first, std::size_t last) {
  const auto n = static_cast<vtkIdType>(last - first);
  vtkNew<vtkPoints> points;
  points->SetData(vector_array("Points", s.x, s.y, s.z, first, last));
  d->SetPoints(points);

  vtkNew<vtkTypeInt64Array> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  std::iota(offsets->GetPointer(0), offsets->GetPointer(0) + n + 1, vtkTypeInt64{0});
  std::iota(connectivity->GetPointer(0), connectivity->GetPointer(0) + n, vtkTypeInt64{0});
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  verts->SetData(offsets, connectivity);

  vtkPointData* pd = d->GetPointData();
  vtkNew<vtkTypeInt64Array> id;
  id->SetName("id");
  id->SetNumberOfValues(n);
  std::iota(id->GetPointer(0), id->GetPointer(0) + n, static_cast<vtkTypeInt64>(first));
  pd->AddArray(id);
  vtkNew<vtkTypeInt32Array> group;
  group->SetName("group");
  group->SetNumberOfValues(n);
  std::copy(s.group.begin() + static_cast<std::ptrdiff_t>(first),
            s.group.begin() + static_cast<std::ptrdiff_t>(last), group->GetPointer(0));
  pd->AddArray(group);
  pd->AddArray(scalar_array("radius", s.radius, first, last));
  pd->AddArray(vector_array("velocity", s.vx, s.vy, s.vz, first, last));
  pd->AddArray(vector_array("angular_velocity", s.wx, s.wy, s.wz, first, last));
  pd->AddArray(vector_array("force", s.fx, s.fy, s.fz, first, last));
  add_field_data(d, s);
  return verts;
}

void write_vtu(const sim::Snapshot& s, std::size_t first, std::size_t last, const fs::path& path,
               const ExportOptions& o, const Hook& hook) {
  check_particles(s, path);
  if (first > last || last > s.size())
    bad_snapshot(path, "piece [" + std::to_string(first) + ", " + std::to_string(last) +
                           ") is not within the " + std::to_string(s.size()) + " particles");
  vtkNew<vtkUnstructuredGrid> grid;
  const vtkSmartPointer<vtkCellArray> verts = fill_particles(grid, s, first, last);
  grid->SetCells(VTK_VERTEX, verts);

  vtkNew<vtkXMLUnstructuredGridWriter> w;
  configure(w, o);
  w->SetInputData(grid);
  run_writer(w, path, hook);
}

void write_vtp(const sim::Snapshot& s, const fs::path& path, const ExportOptions& o,
               const Hook& hook) {
  check_particles(s, path);
  vtkNew<vtkPolyData> poly;
  poly->SetVerts(fill_particles(poly, s, 0, s.size()));

  vtkNew<vtkXMLPolyDataWriter> w;
  configure(w, o);
  w->SetInputData(poly);
  run_writer(w, path, hook);
}

void write_particle_file(const sim::Snapshot& s, const fs::path& path, const ExportOptions& o,
                         const Hook& hook) {
  if (o.particles == sim::ParticleFormat::vtu)
    write_vtu(s, 0, s.size(), path, o, hook);
  else
    write_vtp(s, path, o, hook);
}

// --- Gas (.vti) ---

void write_vti(const sim::Snapshot& s, const fs::path& path, const ExportOptions& o,
               const Hook& hook) {
  const sim::GasField& g = s.gas;
  if (g.empty()) bad_snapshot(path, "the snapshot has no gas field");
  if (g.ny <= 0 || g.nz <= 0) bad_snapshot(path, "gas grid of no cells");
  const auto cells = static_cast<std::size_t>(g.ny) * static_cast<std::size_t>(g.nz);
  const std::vector<double>* arrays[] = {&g.eps, &g.pressure, &g.uy, &g.uz, &g.drag_y, &g.drag_z};
  for (const auto* a : arrays)
    if (a->size() != cells) bad_snapshot(path, "gas arrays do not match the ny x nz grid");

  vtkNew<vtkImageData> image;
  image->SetDimensions(2, g.ny + 1, g.nz + 1);
  image->SetSpacing(s.box.lx, g.dy, g.dz);
  image->SetOrigin(0, 0, 0);
  // VTK's cell id is i + (nx-1) (j + (ny-1) k) with one cell along x: k * ny + j, as in GasField.
  vtkCellData* cd = image->GetCellData();
  const std::vector<double> zero(cells, 0.0);
  cd->AddArray(scalar_array("eps", g.eps));
  cd->AddArray(scalar_array("pressure", g.pressure));
  cd->AddArray(vector_array("gas_velocity", zero, g.uy, g.uz));
  cd->AddArray(vector_array("drag", zero, g.drag_y, g.drag_z));
  add_field_data(image, s);

  vtkNew<vtkXMLImageDataWriter> w;
  configure(w, o);
  w->SetInputData(image);
  run_writer(w, path, hook);
}

// --- Column (.vtp) and the ParaView script ---

void write_column(const sim::Box& box, const fs::path& path, const ExportOptions& o,
                  const Hook& hook) {
  for (const double l : {box.lx, box.ly, box.lz})
    if (!(std::isfinite(l) && l > 0)) bad_snapshot(path, "the box has no volume");
  // Corner c is (bit 0: x, bit 1: y, bit 2: z) of the box.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int c = 0; c < 8; ++c)
    points->InsertNextPoint((c & 1) * box.lx, ((c >> 1) & 1) * box.ly, ((c >> 2) & 1) * box.lz);
  vtkNew<vtkCellArray> lines;
  for (vtkIdType c = 0; c < 8; ++c)
    for (const vtkIdType bit : {1, 2, 4})
      if ((c & bit) == 0) lines->InsertNextCell({c, c | bit});
  vtkNew<vtkCellArray> polys;
  polys->InsertNextCell({0, 1, 3, 2});  // Z = 0, counter-clockwise seen from above: normal +Z
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetLines(lines);
  poly->SetPolys(polys);

  // VTK numbers the cells verts, lines, polys: the 12 edges, then the distributor.
  vtkNew<vtkTypeInt32Array> part;
  part->SetName("part");
  part->SetNumberOfValues(13);
  std::fill(part->GetPointer(0), part->GetPointer(0) + 12, 0);
  part->SetValue(12, 1);
  poly->GetCellData()->AddArray(part);
  vtkNew<vtkDoubleArray> extent;
  extent->SetName("box");
  extent->SetNumberOfComponents(3);
  extent->InsertNextTuple3(box.lx, box.ly, box.lz);
  poly->GetFieldData()->AddArray(extent);

  vtkNew<vtkXMLPolyDataWriter> w;
  configure(w, o);
  w->SetInputData(poly);
  run_writer(w, path, hook);
}

// pvpython and ParaView's Python shell; paraview.simple only. Display properties that ParaView
// versions spell differently are set through set_if_known (ParaView 5.11: ShaderPreset,
// ScaleByArray, SetScaleArray, UseScaleFunction, GaussianRadius of the Point Gaussian display).
constexpr const char* kParaViewScript =
    R"PY(# FluidBed: opens the ParaView files of this folder with a useful look (written by FluidBed).
#
#   pvpython open_in_paraview.py          a window of its own, open until you close it
#   paraview --script=open_in_paraview.py
#   ParaView: View > Python Shell > Run Script, and pick this file
#
# particles.pvd  one sphere per particle, of its `radius` (Point Gaussian), coloured by `group`
# gas.pvd        (once the gas is on) the void fraction `eps` on the gas cells, drawn beside the
#                column as in FluidBed's frames ("gas beside": a Transform of "gas", which keeps
#                the column's coordinates and is hidden; show it to see the gas over the bed)
# column.vtp     the box as lines and the distributor (Z = 0) filled, coloured by `part`
#
# Column frame, metres: X depth, Y width, Z up the column. The field data `gravity` (m/s^2) says
# where gravity points at the column's inclination; `time_since_gas_on` is -1 before the gas.
import os
import sys

from paraview.simple import *  # noqa: F401,F403  ParaView's documented scripting module

try:
    HERE = os.path.dirname(os.path.abspath(__file__))
except NameError:  # pasted into a shell: run it from this folder
    HERE = os.getcwd()


def set_if_known(proxy, name, value):
    """Sets a property that another ParaView version may lack or spell otherwise."""
    try:
        setattr(proxy, name, value)
    except (AttributeError, ValueError):
        pass


view = GetActiveViewOrCreate("RenderView")
column = OpenDataFile(os.path.join(HERE, "column.vtp"))
RenameSource("column", column)
column.UpdatePipeline()  # else the bounds are not known yet
x0, x1, y0, y1, z0, z1 = column.GetDataInformation().GetBounds()

particles = OpenDataFile(os.path.join(HERE, "particles.pvd"))
RenameSource("particles", particles)
particles_display = Show(particles, view)
particles_display.SetRepresentationType("Point Gaussian")
set_if_known(particles_display, "ShaderPreset", "Sphere")
set_if_known(particles_display, "ScaleByArray", 1)
set_if_known(particles_display, "SetScaleArray", ["POINTS", "radius"])
set_if_known(particles_display, "UseScaleFunction", 0)  # the radius as it is, in metres
set_if_known(particles_display, "GaussianRadius", 1.0)
ColorBy(particles_display, ("POINTS", "group"))

gas_pvd = os.path.join(HERE, "gas.pvd")
if os.path.exists(gas_pvd):
    gas = OpenDataFile(gas_pvd)
    RenameSource("gas", gas)
    beside = Transform(Input=gas)
    RenameSource("gas beside", beside)
    beside.Transform.Translate = [0.0, 1.2 * (y1 - y0), 0.0]
    gas_display = Show(beside, view)
    gas_display.SetRepresentationType("Surface")
    ColorBy(gas_display, ("CELLS", "eps"))
    gas_display.SetScalarBarVisibility(view, True)

column_display = Show(column, view)
column_display.SetRepresentationType("Surface")
ColorBy(column_display, ("CELLS", "part"))
set_if_known(column_display, "LineWidth", 2.0)

GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
SetActiveSource(particles)
# Through the depth (from +X), Y to the right, Z up: the column as FluidBed draws it upright.
view.CameraFocalPoint = [0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (z0 + z1)]
view.CameraPosition = [x1 + 4.0 * (z1 - z0), 0.5 * (y0 + y1), 0.5 * (z0 + z1)]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.ResetCamera()
Render(view)

# pvpython ends with the script: keep its window until it is closed. ParaView's own shell has
# a window already (and no command-line arguments).
if __name__ == "__main__" and sys.argv and sys.argv[0].endswith("open_in_paraview.py"):
    try:
        Interact(view)
    except Exception:  # no interactive window (e.g. pvpython --force-offscreen-rendering)
        pass
)PY";

// --- Reading back ---

[[noreturn]] void bad_file(const fs::path& path, const std::string& what) {
  throw std::runtime_error("cannot read " + path.string() + ": " + what);
}

void require_file(const fs::path& path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return;
  bad_file(path, fs::exists(path, ec) ? "not a regular file" : "no such file");
}

// A VTK XML file ends with its root's closing tag. VTK's parser stops at <AppendedData>, and a
// reader given raw data cut short by a few bytes fills the rest silently: check the end here.
void require_complete(const fs::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) bad_file(path, "cannot open");
  const std::streamoff size = in.tellg();
  const std::streamoff tail = std::min<std::streamoff>(size, 64);
  std::string end(static_cast<std::size_t>(tail), '\0');
  in.seekg(size - tail);
  in.read(end.data(), tail);
  if (!in) bad_file(path, "cannot read");
  while (!end.empty() && std::isspace(static_cast<unsigned char>(end.back()))) end.pop_back();
  const std::string close = "</VTKFile>";
  if (end.size() < close.size() || end.compare(end.size() - close.size(), close.size(), close) != 0)
    bad_file(path, "truncated (the file does not end with </VTKFile>)");
}

// Runs a reader on path; throws on any error it reports. The output stays owned by the reader.
void run_reader(vtkXMLReader* r, const fs::path& path, const char* what) {
  require_file(path);
  VtkErrors errors({r});
  VtkErrors pipeline({r->GetExecutive()});
  r->SetParserErrorObserver(errors.command());  // malformed XML, short appended data
  if (!r->CanReadFile(path.c_str()))
    bad_file(path, std::string("not a VTK XML ") + what + " file (or its header is damaged)");
  require_complete(path);
  r->SetFileName(path.c_str());
  r->Update();
  if (errors.any()) bad_file(path, errors.text());
  if (pipeline.any()) bad_file(path, pipeline.text());
  if (r->GetErrorCode() != 0)
    bad_file(path, vtkErrorCode::GetStringFromErrorCode(r->GetErrorCode()));
}

// A particle file: an UnstructuredGrid (.vtu) or a PolyData (.vtp), told by its content.
vtkSmartPointer<vtkPointSet> read_point_set(const fs::path& path) {
  require_file(path);
  vtkSmartPointer<vtkXMLReader> r;
  const char* kind = nullptr;
  if (vtkNew<vtkXMLUnstructuredGridReader> u; u->CanReadFile(path.c_str())) {
    r = u.Get();
    kind = "UnstructuredGrid";
  } else if (vtkNew<vtkXMLPolyDataReader> p; p->CanReadFile(path.c_str())) {
    r = p.Get();
    kind = "PolyData";
  } else {
    bad_file(path,
             "not a VTK XML UnstructuredGrid (.vtu) or PolyData (.vtp) file (or its header is "
             "damaged)");
  }
  run_reader(r, path, kind);
  vtkSmartPointer<vtkPointSet> d = vtkPointSet::SafeDownCast(r->GetOutputAsDataSet());
  if (!d) bad_file(path, std::string("no ") + kind + " in the file");
  if (d->GetNumberOfPoints() > 0 && !d->GetPoints()) bad_file(path, "no points");
  return d;
}

vtkDataArray* require_array(vtkFieldData* fd, const char* name, int components, vtkIdType tuples,
                            const fs::path& path) {
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  if (!a) bad_file(path, std::string("no array '") + name + "'");
  if (a->GetNumberOfComponents() != components)
    bad_file(path, std::string("array '") + name + "' has " +
                       std::to_string(a->GetNumberOfComponents()) + " components, expected " +
                       std::to_string(components));
  if (a->GetNumberOfTuples() != tuples)
    bad_file(path, std::string("array '") + name + "' has " +
                       std::to_string(a->GetNumberOfTuples()) + " tuples, expected " +
                       std::to_string(tuples));
  return a;
}

// Component c of tuple order[i] of a, for i in [0, n), into out (bit-exact for Float64).
void gather(vtkDataArray* a, int c, const std::vector<vtkIdType>& order, std::vector<double>& out) {
  out.resize(order.size());
  const int nc = a->GetNumberOfComponents();
  if (auto* d = vtkDoubleArray::SafeDownCast(a)) {
    const double* p = d->GetPointer(0);
    for (std::size_t i = 0; i < order.size(); ++i) out[i] = p[order[i] * nc + c];
  } else {
    for (std::size_t i = 0; i < order.size(); ++i) out[i] = a->GetComponent(order[i], c);
  }
}

std::vector<std::int64_t> int64_values(vtkDataArray* a) {
  const vtkIdType n = a->GetNumberOfTuples();
  std::vector<std::int64_t> out(static_cast<std::size_t>(n));
  if (auto* i64 = vtkTypeInt64Array::SafeDownCast(a))
    std::copy(i64->GetPointer(0), i64->GetPointer(0) + n, out.begin());
  else
    for (vtkIdType i = 0; i < n; ++i)
      out[static_cast<std::size_t>(i)] =
          static_cast<std::int64_t>(std::llround(a->GetComponent(i, 0)));
  return out;
}

// The point arrays every FluidBed particle file has (force too, but an initial state needs none).
// A file with none of FluidBed's own (id, group) is someone else's: say so, with what it holds.
void require_particle_arrays(vtkPointData* pd, const fs::path& path) {
  static constexpr const char* kNeeded[] = {"id", "group", "radius", "velocity",
                                            "angular_velocity"};
  const auto has = [pd](const char* name) { return pd && pd->GetAbstractArray(name) != nullptr; };
  if (!has("id") && !has("group")) {
    std::string found;
    for (int i = 0; pd && i < pd->GetNumberOfArrays(); ++i) {
      const char* name = pd->GetAbstractArray(i)->GetName();
      found += (found.empty() ? "" : ", ") + std::string(name ? name : "(unnamed)");
    }
    bad_file(path,
             "not a FluidBed particle file: no point arrays 'id' and 'group' (its point "
             "arrays: " +
                 (found.empty() ? std::string("none") : found) +
                 "; FluidBed writes id, group, radius, velocity, angular_velocity, force)");
  }
  for (const char* name : kNeeded)
    if (!has(name))
      bad_file(path, std::string("no point array '") + name +
                         "' (a FluidBed particle file has id, group, radius, velocity, "
                         "angular_velocity, force)");
}

double field_value(vtkFieldData* fd, const char* name, int c, const fs::path& path,
                   int components = 1) {
  return require_array(fd, name, components, 1, path)->GetComponent(0, c);
}

void read_field_data(vtkFieldData* fd, sim::Snapshot& s, const fs::path& path) {
  s.time = field_value(fd, "time", 0, path);
  vtkDataArray* step = require_array(fd, "step", 1, 1, path);
  if (auto* i64 = vtkTypeInt64Array::SafeDownCast(step))
    s.step = i64->GetValue(0);
  else
    s.step = static_cast<std::int64_t>(std::llround(step->GetComponent(0, 0)));
  s.angle_deg = field_value(fd, "angle_deg", 0, path);
  s.inlet_velocity = field_value(fd, "inlet_velocity", 0, path);
  s.box.lx = field_value(fd, "box", 0, path, 3);
  s.box.ly = field_value(fd, "box", 1, path, 3);
  s.box.lz = field_value(fd, "box", 2, path, 3);
  // Since the .vtu (older .vtp files lack them).
  if (fd && fd->GetArray("gravity")) {
    s.gravity.x = field_value(fd, "gravity", 0, path, 3);
    s.gravity.y = field_value(fd, "gravity", 1, path, 3);
    s.gravity.z = field_value(fd, "gravity", 2, path, 3);
  }
  if (fd && fd->GetArray("time_since_gas_on"))
    s.time_since_gas_on = field_value(fd, "time_since_gas_on", 0, path);
}

std::string xml_type_name(vtkAbstractArray* a) {
  const int t = a->GetDataType();
  if (t == VTK_DOUBLE) return "Float64";
  if (t == VTK_FLOAT) return "Float32";
  if (t == VTK_BIT) return "Bit";
  if (auto* d = vtkDataArray::SafeDownCast(a)) {
    const bool is_signed = d->GetDataTypeMin() < 0;
    return (is_signed ? "Int" : "UInt") + std::to_string(8 * a->GetDataTypeSize());
  }
  return a->GetDataTypeAsString();
}

void describe(vtkFieldData* fd, const char* where, std::vector<VtkArrayInfo>& out) {
  if (!fd) return;
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i) {
    vtkAbstractArray* a = fd->GetAbstractArray(i);
    VtkArrayInfo info;
    info.where = where;
    info.name = a->GetName() ? a->GetName() : "";
    info.type = xml_type_name(a);
    info.components = a->GetNumberOfComponents();
    info.tuples = a->GetNumberOfTuples();
    if (auto* d = vtkDataArray::SafeDownCast(a))
      for (vtkIdType k = 0; k < d->GetNumberOfTuples(); ++k)
        for (int c = 0; c < d->GetNumberOfComponents(); ++c)
          info.values.push_back(d->GetComponent(k, c));
    out.push_back(std::move(info));
  }
}

// --- .pvd series ---

std::string format_time(double t) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, t);  // shortest form that round-trips
  return std::string(buf, r.ptr);
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void write_pvd(const fs::path& pvd, const std::vector<PvdEntry>& entries, const Hook& hook) {
  std::string text =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"";
  text += std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
  text += "\" header_type=\"UInt64\">\n  <Collection>\n";
  for (const PvdEntry& e : entries)
    text += "    <DataSet timestep=\"" + format_time(e.time) + "\" group=\"\" part=\"0\" file=\"" +
            xml_escape(e.file) + "\"/>\n";
  text += "  </Collection>\n</VTKFile>\n";
  write_text(pvd, text, hook);
}

void check_entry(double time, const std::string& file, const fs::path& pvd) {
  if (!std::isfinite(time))
    throw std::invalid_argument("cannot add to " + pvd.string() + ": time is not finite");
  if (file.empty())
    throw std::invalid_argument("cannot add to " + pvd.string() + ": empty file name");
}

std::string index_name(const char* stem, std::size_t index, const char* ext) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s_%06zu%s", stem, index, ext);
  return buf;
}

}  // namespace

// --- Public API ---

const char* particle_extension(sim::ParticleFormat format) {
  return format == sim::ParticleFormat::vtu ? ".vtu" : ".vtp";
}

double written_time(const sim::Snapshot& s) {
  return s.dt > 0 ? static_cast<double>(s.step) * s.dt : s.time;
}

double series_time(const sim::Snapshot& s) {
  return s.time_since_gas_on >= 0 ? s.time_since_gas_on : written_time(s);
}

void write_particles_vtu(const sim::Snapshot& s, const std::filesystem::path& path,
                         const ExportOptions& o) {
  write_vtu(s, 0, s.size(), path, o, nullptr);
}

void write_particles_vtu_piece(const sim::Snapshot& s, std::size_t first, std::size_t last,
                               const std::filesystem::path& path, const ExportOptions& o) {
  write_vtu(s, first, last, path, o, nullptr);
}

void write_particles_vtp(const sim::Snapshot& s, const std::filesystem::path& path,
                         const ExportOptions& o) {
  write_vtp(s, path, o, nullptr);
}

void write_particles(const sim::Snapshot& s, const std::filesystem::path& path,
                     const ExportOptions& o) {
  write_particle_file(s, path, o, nullptr);
}

void write_column_vtp(const sim::Box& box, const std::filesystem::path& path,
                      const ExportOptions& o) {
  write_column(box, path, o, nullptr);
}

std::string paraview_script() { return kParaViewScript; }

void write_paraview_script(const std::filesystem::path& path) {
  write_text(path, kParaViewScript, nullptr);
}

void write_gas_vti(const sim::Snapshot& s, const std::filesystem::path& path,
                   const ExportOptions& o) {
  write_vti(s, path, o, nullptr);
}

std::shared_ptr<sim::Snapshot> read_particles_snapshot(const std::filesystem::path& path) {
  const vtkSmartPointer<vtkPointSet> d = read_point_set(path);
  const vtkIdType n = d->GetNumberOfPoints();
  vtkPointData* pd = d->GetPointData();
  require_particle_arrays(pd, path);

  // Sort by id (the files written here are in id order already).
  const std::vector<std::int64_t> ids = int64_values(require_array(pd, "id", 1, n, path));
  std::vector<vtkIdType> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), vtkIdType{0});
  std::stable_sort(order.begin(), order.end(), [&](vtkIdType a, vtkIdType b) {
    return ids[static_cast<std::size_t>(a)] < ids[static_cast<std::size_t>(b)];
  });

  auto s = std::make_shared<sim::Snapshot>();
  if (n > 0) {
    vtkDataArray* xyz = d->GetPoints()->GetData();
    gather(xyz, 0, order, s->x);
    gather(xyz, 1, order, s->y);
    gather(xyz, 2, order, s->z);
  }
  const auto vector = [&](const char* name, std::vector<double>& a, std::vector<double>& b,
                          std::vector<double>& c) {
    vtkDataArray* array = require_array(pd, name, 3, n, path);
    gather(array, 0, order, a);
    gather(array, 1, order, b);
    gather(array, 2, order, c);
  };
  vector("velocity", s->vx, s->vy, s->vz);
  vector("angular_velocity", s->wx, s->wy, s->wz);
  vector("force", s->fx, s->fy, s->fz);
  gather(require_array(pd, "radius", 1, n, path), 0, order, s->radius);
  vtkDataArray* group = require_array(pd, "group", 1, n, path);
  s->group.resize(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < order.size(); ++i)
    s->group[i] = static_cast<std::int32_t>(group->GetComponent(order[i], 0));
  read_field_data(d->GetFieldData(), *s, path);
  return s;
}

sim::ParticleTable read_particles_vtk(const std::filesystem::path& path) {
  const vtkSmartPointer<vtkPointSet> d = read_point_set(path);
  const vtkIdType n = d->GetNumberOfPoints();
  vtkPointData* pd = d->GetPointData();
  require_particle_arrays(pd, path);

  sim::ParticleTable t;
  t.source = path.string();
  std::vector<vtkIdType> order(static_cast<std::size_t>(n));  // the file's order
  std::iota(order.begin(), order.end(), vtkIdType{0});
  t.id = int64_values(require_array(pd, "id", 1, n, path));
  vtkDataArray* group = require_array(pd, "group", 1, n, path);
  t.group.resize(order.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    t.group[i] = static_cast<std::int32_t>(group->GetComponent(order[i], 0));
  if (n > 0) {
    vtkDataArray* xyz = d->GetPoints()->GetData();
    gather(xyz, 0, order, t.x);
    gather(xyz, 1, order, t.y);
    gather(xyz, 2, order, t.z);
  }
  vtkDataArray* v = require_array(pd, "velocity", 3, n, path);
  gather(v, 0, order, t.vx);
  gather(v, 1, order, t.vy);
  gather(v, 2, order, t.vz);
  vtkDataArray* w = require_array(pd, "angular_velocity", 3, n, path);
  gather(w, 0, order, t.wx);
  gather(w, 1, order, t.wy);
  gather(w, 2, order, t.wz);
  gather(require_array(pd, "radius", 1, n, path), 0, order, t.radius);
  t.row.resize(order.size());
  std::iota(t.row.begin(), t.row.end(), std::size_t{0});
  return t;
}

sim::GasField read_gas_vti(const std::filesystem::path& path) {
  vtkNew<vtkXMLImageDataReader> r;
  run_reader(r, path, "ImageData");
  vtkImageData* image = r->GetOutput();
  if (!image) bad_file(path, "no ImageData in the file");
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] != 2 || dims[1] < 2 || dims[2] < 2)
    bad_file(path, "image dimensions " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
                       " x " + std::to_string(dims[2]) + ", expected 2 x (ny+1) x (nz+1)");
  sim::GasField g;
  g.ny = dims[1] - 1;
  g.nz = dims[2] - 1;
  double spacing[3];
  image->GetSpacing(spacing);
  g.dy = spacing[1];
  g.dz = spacing[2];
  const vtkIdType cells = static_cast<vtkIdType>(g.ny) * g.nz;
  std::vector<vtkIdType> order(static_cast<std::size_t>(cells));
  std::iota(order.begin(), order.end(), vtkIdType{0});
  vtkCellData* cd = image->GetCellData();
  gather(require_array(cd, "eps", 1, cells, path), 0, order, g.eps);
  gather(require_array(cd, "pressure", 1, cells, path), 0, order, g.pressure);
  vtkDataArray* u = require_array(cd, "gas_velocity", 3, cells, path);
  gather(u, 1, order, g.uy);
  gather(u, 2, order, g.uz);
  vtkDataArray* d = require_array(cd, "drag", 3, cells, path);
  gather(d, 1, order, g.drag_y);
  gather(d, 2, order, g.drag_z);
  return g;
}

VtkFileInfo inspect_vtk_file(const std::filesystem::path& path) {
  require_file(path);
  VtkFileInfo info;
  vtkSmartPointer<vtkXMLReader> r;
  if (vtkNew<vtkXMLUnstructuredGridReader> u; u->CanReadFile(path.c_str())) {
    r = u.Get();
    info.data_type = "UnstructuredGrid";
  } else if (vtkNew<vtkXMLPolyDataReader> p; p->CanReadFile(path.c_str())) {
    r = p.Get();
    info.data_type = "PolyData";
  } else if (vtkNew<vtkXMLImageDataReader> i; i->CanReadFile(path.c_str())) {
    r = i.Get();
    info.data_type = "ImageData";
  } else {
    bad_file(path, "not a VTK XML UnstructuredGrid, PolyData or ImageData file");
  }
  run_reader(r, path, info.data_type.c_str());
  vtkDataSet* d = r->GetOutputAsDataSet();
  if (!d) bad_file(path, "no data set in the file");
  info.points = d->GetNumberOfPoints();
  info.cells = d->GetNumberOfCells();
  if (auto* poly = vtkPolyData::SafeDownCast(d)) info.vertex_cells = poly->GetNumberOfVerts();
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(d))
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
      info.vertex_cells += grid->GetCellType(c) == VTK_VERTEX ? 1 : 0;
  if (auto* image = vtkImageData::SafeDownCast(d)) {
    image->GetDimensions(info.dimensions);
    image->GetSpacing(info.spacing);
    image->GetOrigin(info.origin);
  }
  describe(d->GetPointData(), "point", info.arrays);
  describe(d->GetCellData(), "cell", info.arrays);
  describe(d->GetFieldData(), "field", info.arrays);
  return info;
}

PvdSeries::PvdSeries(std::filesystem::path pvd) : pvd_(std::move(pvd)) {}

void PvdSeries::add(double time, std::string file_relative_to_pvd_dir) {
  check_entry(time, file_relative_to_pvd_dir, pvd_);
  entries_.push_back({time, std::move(file_relative_to_pvd_dir)});
  try {
    write_pvd(pvd_, entries_, nullptr);
  } catch (...) {
    entries_.pop_back();
    throw;
  }
}

const std::vector<PvdEntry>& PvdSeries::entries() const { return entries_; }

std::vector<PvdEntry> PvdSeries::read(const std::filesystem::path& pvd) {
  require_file(pvd);
  vtkNew<vtkXMLDataParser> parser;
  VtkErrors errors({parser});
  parser->SetFileName(pvd.c_str());
  if (!parser->Parse() || errors.any())
    bad_file(pvd, "not well-formed XML" + (errors.any() ? " (" + errors.text() + ")" : ""));
  vtkXMLDataElement* root = parser->GetRootElement();
  const auto is = [](const char* a, const char* b) { return a && std::string(a) == b; };
  if (!root || !is(root->GetName(), "VTKFile") || !is(root->GetAttribute("type"), "Collection"))
    bad_file(pvd, "not a VTKFile of type Collection");
  if (root->GetNumberOfNestedElements() != 1 ||
      !is(root->GetNestedElement(0)->GetName(), "Collection"))
    bad_file(pvd, "expected exactly one <Collection> in <VTKFile>");
  vtkXMLDataElement* collection = root->GetNestedElement(0);
  std::vector<PvdEntry> entries;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = collection->GetNestedElement(i);
    const std::string where = "<DataSet> number " + std::to_string(i + 1);
    if (!is(e->GetName(), "DataSet"))
      bad_file(pvd, "unexpected <" + std::string(e->GetName() ? e->GetName() : "") +
                        "> in <Collection>");
    const char* t = e->GetAttribute("timestep");
    const char* file = e->GetAttribute("file");
    if (!t || !file || !*file) bad_file(pvd, where + " lacks a timestep or file attribute");
    PvdEntry entry{0.0, file};
    const char* end = t + std::char_traits<char>::length(t);
    const auto r = std::from_chars(t, end, entry.time);
    if (r.ec != std::errc() || r.ptr != end)
      bad_file(pvd, where + " has timestep \"" + std::string(t) + "\", not a number");
    entries.push_back(std::move(entry));
  }
  return entries;
}

// --- VtkExporter ---

VtkExporter::VtkExporter(std::filesystem::path dir, ExportOptions o)
    : dir_(std::move(dir)), options_(o) {
  std::filesystem::create_directories(dir_);
}

void VtkExporter::write(const sim::Snapshot& s) {
  const std::string particles_file =
      index_name("particles", count_, particle_extension(options_.particles));
  const std::string gas_file = index_name("gas", count_, ".vti");
  const bool has_gas = !s.gas.empty();
  const double time = series_time(s);
  check_entry(time, particles_file, dir_ / "particles.pvd");

  if (!column_written_) {  // the box is the run's: once
    write_column(s.box, dir_ / "column.vtp", options_, before_rename);
    write_text(dir_ / "open_in_paraview.py", kParaViewScript, before_rename);
    column_written_ = true;
  }
  write_particle_file(s, dir_ / particles_file, options_, before_rename);
  if (has_gas) write_vti(s, dir_ / gas_file, options_, before_rename);

  // The series in memory change only once both .pvd files are on disk; after a failure the next
  // write() rewrites them whole, so a .pvd that got ahead is put right.
  std::vector<PvdEntry> particles = particle_entries_, gas = gas_entries_;
  particles.push_back({time, particles_file});
  write_pvd(dir_ / "particles.pvd", particles, before_rename);
  if (has_gas) {
    gas.push_back({time, gas_file});
    write_pvd(dir_ / "gas.pvd", gas, before_rename);
  }
  particle_entries_ = std::move(particles);
  gas_entries_ = std::move(gas);
  ++count_;
}

std::size_t VtkExporter::count() const { return count_; }

void VtkExporter::resume(std::size_t count) {
  namespace fs = std::filesystem;
  const auto keep = [&](const fs::path& pvd) {
    std::vector<PvdEntry> entries;
    std::error_code error;
    if (fs::exists(pvd, error)) entries = PvdSeries::read(pvd);
    std::vector<PvdEntry> kept;
    for (const PvdEntry& entry : entries) {
      if (kept.size() >= count) {
        fs::remove(pvd.parent_path() / entry.file, error);  // written after the checkpoint
      } else {
        kept.push_back(entry);
      }
    }
    return kept;
  };
  particle_entries_ = keep(dir_ / "particles.pvd");
  gas_entries_ = keep(dir_ / "gas.pvd");
  if (particle_entries_.size() != count)
    throw std::runtime_error(
        (dir_ / "particles.pvd").string() + ": holds " + std::to_string(particle_entries_.size()) +
        " entries, the checkpoint " + std::to_string(count) + "; the series cannot be continued");
  count_ = count;
  if (count > 0) {
    write_pvd(dir_ / "particles.pvd", particle_entries_, before_rename);
    if (!gas_entries_.empty()) write_pvd(dir_ / "gas.pvd", gas_entries_, before_rename);
  }
  std::error_code error;
  column_written_ = fs::exists(dir_ / "column.vtp", error);
}

}  // namespace render
