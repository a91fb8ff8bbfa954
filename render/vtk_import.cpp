// ParaView files read back: particles (.vtu, .vtp) into a Snapshot or a ParticleTable, gas (.vti)
// into a GasField, any of them described (inspect_vtk_file), and .pvd collections; every damaged,
// truncated or foreign file refused with its path and what is wrong.
#include "render/vtk_errors.h"
#include "render/vtk_export.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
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
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numeric>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace render {

namespace {

namespace fs = std::filesystem;
using detail::VtkErrors;

[[noreturn]] void bad_file(const fs::path& path, const std::string& what) {
  throw std::runtime_error("cannot read " + path.string() + ": " + what);
}

// The most a file FluidBed reads may declare: its particles (particles.count's limit), the
// components of an array (a 3 x 3 tensor), image extents (points along an axis, in all).
constexpr long long kMaxDeclaredPoints = 5'000'000;
constexpr long long kMaxComponents = 9;
constexpr long long kMaxExtent = 100'000;
constexpr long long kMaxImagePoints = 100'000'000;
constexpr std::size_t kMaxXmlScan = std::size_t{1} << 30;  // bytes of XML read for the check

// The XML part of a file (up to <AppendedData>, or all of it), at most kMaxXmlScan bytes.
std::string xml_part(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) bad_file(path, "cannot open");
  std::string text;
  std::vector<char> chunk(1 << 20);
  while (in && text.size() < kMaxXmlScan) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const std::size_t from = text.size() > 16 ? text.size() - 16 : 0;
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (const std::size_t at = text.find("<AppendedData", from); at != std::string::npos) {
      text.resize(at);
      break;
    }
  }
  return text;
}

// Every value of an attribute `name="..."` in text, as its text.
std::vector<std::string> attribute_values(const std::string& text, const std::string& name) {
  std::vector<std::string> out;
  const std::string key = " " + name + "=\"";
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) {
    const std::size_t begin = at + key.size(), end = text.find('"', begin);
    if (end == std::string::npos || end - begin > 200) break;
    out.push_back(text.substr(begin, end - begin));
  }
  return out;
}

// The integers of an attribute value ("12", "0 1 0 40 0 6"); false when one is not an integer.
bool integers_of(const std::string& value, std::vector<long long>& out) {
  out.clear();
  const char* p = value.data();
  const char* end = value.data() + value.size();
  while (p < end) {
    while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (p == end) break;
    long long v = 0;
    const auto [next, error] = std::from_chars(p, end, v);
    if (error != std::errc() || (next < end && !std::isspace(static_cast<unsigned char>(*next))))
      return false;
    out.push_back(v);
    p = next;
  }
  return true;
}

// The sizes the XML header declares, checked before VTK's reader allocates or indexes with
// them: counts non-negative and within what a FluidBed file can hold, extents ordered and
// bounded.
void require_sane_sizes(const fs::path& path) {
  const std::string text = xml_part(path);
  std::vector<long long> values;
  for (const char* name : {"NumberOfPoints", "NumberOfCells", "NumberOfVerts", "NumberOfLines",
                           "NumberOfStrips", "NumberOfPolys", "NumberOfTuples"})
    for (const std::string& value : attribute_values(text, name)) {
      if (!integers_of(value, values) || values.size() != 1 || values[0] < 0 ||
          values[0] > kMaxDeclaredPoints)
        bad_file(path, std::string(name) + "=\"" + value + "\" is not a count in 0.." +
                           std::to_string(kMaxDeclaredPoints));
    }
  for (const std::string& value : attribute_values(text, "NumberOfComponents"))
    if (!integers_of(value, values) || values.size() != 1 || values[0] < 1 ||
        values[0] > kMaxComponents)
      bad_file(path, "NumberOfComponents=\"" + value + "\" is not in 1.." +
                         std::to_string(kMaxComponents));
  for (const char* name : {"WholeExtent", "Extent"})
    for (const std::string& value : attribute_values(text, name)) {
      long long points = 1;
      bool good = integers_of(value, values) && values.size() == 6;
      for (std::size_t a = 0; good && a < 3; ++a) {
        const long long lo = values[2 * a], hi = values[2 * a + 1];
        good = lo >= -kMaxExtent && hi <= kMaxExtent && hi >= lo;
        if (good) points *= hi - lo + 1;
      }
      if (!good || points > kMaxImagePoints)
        bad_file(path, std::string(name) + "=\"" + value +
                           "\" is not an extent of 6 ordered integers within +-" +
                           std::to_string(kMaxExtent) + " and " + std::to_string(kMaxImagePoints) +
                           " points");
    }
}

void require_file(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    bad_file(path, fs::exists(path, ec) ? "not a regular file" : "no such file");
  require_sane_sizes(path);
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

}  // namespace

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

sim::GasField read_gas_vti(const std::filesystem::path& path, double slice_x) {
  vtkNew<vtkXMLImageDataReader> r;
  run_reader(r, path, "ImageData");
  vtkImageData* image = r->GetOutput();
  if (!image) bad_file(path, "no ImageData in the file");
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
    bad_file(path, "image dimensions " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
                       " x " + std::to_string(dims[2]) +
                       ", expected 2 x (ny+1) x (nz+1), or (nx+1) x (ny+1) x (nz+1) for the 3-D "
                       "gas");
  const double cells3 = static_cast<double>(dims[0] - 1) * (dims[1] - 1) * (dims[2] - 1);
  if (cells3 > 1e9) bad_file(path, "a gas grid of " + std::to_string(cells3) + " cells");
  // The file's cells, i through the depth fastest: one cell through the depth for the
  // depth-averaged gas (with its drag), nx for the 3-D gas (without).
  sim::GasField3 g;
  g.nx = dims[0] - 1;
  g.ny = dims[1] - 1;
  g.nz = dims[2] - 1;
  double spacing[3];
  image->GetSpacing(spacing);
  g.dx = spacing[0];
  g.dy = spacing[1];
  g.dz = spacing[2];
  const auto cells = static_cast<vtkIdType>(cells3);
  std::vector<vtkIdType> order(static_cast<std::size_t>(cells));
  std::iota(order.begin(), order.end(), vtkIdType{0});
  vtkCellData* cd = image->GetCellData();
  gather(require_array(cd, "eps", 1, cells, path), 0, order, g.eps);
  gather(require_array(cd, "pressure", 1, cells, path), 0, order, g.pressure);
  vtkDataArray* u = require_array(cd, "gas_velocity", 3, cells, path);
  gather(u, 1, order, g.uy);
  gather(u, 2, order, g.uz);
  if (g.nx == 1) {
    sim::GasField two_d = sim::view_of(g);  // the values themselves
    vtkDataArray* d = require_array(cd, "drag", 3, cells, path);
    gather(d, 1, order, two_d.drag_y);
    gather(d, 2, order, two_d.drag_z);
    return two_d;
  }
  // The slice that holds slice_x (what the run's output.slice_x showed), or the depth average.
  if (slice_x >= 0 && (!(g.dx > 0) || !std::isfinite(g.dx)))
    bad_file(path, "the x spacing " + std::to_string(g.dx) + " of a 3-D gas grid");
  g.slice = sim::slice_through(slice_x, g.dx, g.nx);
  return sim::view_of(g);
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

}  // namespace render
