// ParaView export: Snapshot -> .vtp / .vti through VTK's XML writers, the readers back, and the
// hand-written .pvd collections.
//
// --- Helpers: errors, atomic rename, writer settings ---
// --- Particles (.vtp) ---
// --- Gas (.vti) ---
// --- Reading back ---
// --- .pvd series ---
// --- VtkExporter ---
#include "render/vtk_export.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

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

vtkSmartPointer<vtkDoubleArray> scalar_array(const char* name, const std::vector<double>& v) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(1);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
  std::copy(v.begin(), v.end(), a->GetPointer(0));
  return a;
}

// Three per-particle (or per-cell) vectors interleaved as one 3-component array.
vtkSmartPointer<vtkDoubleArray> vector_array(const char* name, const std::vector<double>& a,
                                             const std::vector<double>& b,
                                             const std::vector<double>& c) {
  auto v = vtkSmartPointer<vtkDoubleArray>::New();
  v->SetName(name);
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(static_cast<vtkIdType>(a.size()));
  double* p = v->GetPointer(0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    p[3 * i] = a[i];
    p[3 * i + 1] = b[i];
    p[3 * i + 2] = c[i];
  }
  return v;
}

vtkSmartPointer<vtkDoubleArray> single_value(const char* name, double x) {
  return scalar_array(name, std::vector<double>{x});
}

void add_field_data(vtkDataObject* d, const sim::Snapshot& s) {
  vtkFieldData* f = d->GetFieldData();
  f->AddArray(single_value("time", s.time));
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
}

// --- Particles (.vtp) ---

void check_particles(const sim::Snapshot& s, const fs::path& path) {
  const std::size_t n = s.size();
  const std::vector<double>* arrays[] = {&s.y,  &s.z,  &s.vx, &s.vy, &s.vz, &s.wx,
                                         &s.wy, &s.wz, &s.fx, &s.fy, &s.fz, &s.radius};
  for (const auto* a : arrays)
    if (a->size() != n) bad_snapshot(path, "particle arrays of different lengths");
  if (s.group.size() != n) bad_snapshot(path, "particle arrays of different lengths");
}

void write_vtp(const sim::Snapshot& s, const fs::path& path, const ExportOptions& o,
               const Hook& hook) {
  check_particles(s, path);
  const auto n = static_cast<vtkIdType>(s.size());
  vtkNew<vtkPolyData> poly;

  vtkNew<vtkPoints> points;
  points->SetData(vector_array("Points", s.x, s.y, s.z));
  poly->SetPoints(points);

  // One vertex per particle: offsets 0..n, connectivity 0..n-1.
  vtkNew<vtkTypeInt64Array> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  std::iota(offsets->GetPointer(0), offsets->GetPointer(0) + n + 1, vtkTypeInt64{0});
  std::iota(connectivity->GetPointer(0), connectivity->GetPointer(0) + n, vtkTypeInt64{0});
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  poly->SetVerts(verts);

  vtkPointData* pd = poly->GetPointData();
  vtkNew<vtkTypeInt64Array> id;
  id->SetName("id");
  id->SetNumberOfValues(n);
  std::iota(id->GetPointer(0), id->GetPointer(0) + n, vtkTypeInt64{0});
  pd->AddArray(id);
  vtkNew<vtkTypeInt32Array> group;
  group->SetName("group");
  group->SetNumberOfValues(n);
  std::copy(s.group.begin(), s.group.end(), group->GetPointer(0));
  pd->AddArray(group);
  pd->AddArray(scalar_array("radius", s.radius));
  pd->AddArray(vector_array("velocity", s.vx, s.vy, s.vz));
  pd->AddArray(vector_array("angular_velocity", s.wx, s.wy, s.wz));
  pd->AddArray(vector_array("force", s.fx, s.fy, s.fz));
  add_field_data(poly, s);

  vtkNew<vtkXMLPolyDataWriter> w;
  configure(w, o);
  w->SetInputData(poly);
  run_writer(w, path, hook);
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

  const fs::path tmp = temporary_for(pvd);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write " + pvd.string() + " (disk full or not writable?)");
    }
  }
  commit(tmp, pvd, hook);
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

void write_particles_vtp(const sim::Snapshot& s, const std::filesystem::path& path,
                         const ExportOptions& o) {
  write_vtp(s, path, o, nullptr);
}

void write_gas_vti(const sim::Snapshot& s, const std::filesystem::path& path,
                   const ExportOptions& o) {
  write_vti(s, path, o, nullptr);
}

std::shared_ptr<sim::Snapshot> read_particles_vtp(const std::filesystem::path& path) {
  vtkNew<vtkXMLPolyDataReader> r;
  run_reader(r, path, "PolyData");
  vtkPolyData* poly = r->GetOutput();
  if (!poly) bad_file(path, "no PolyData in the file");
  const vtkIdType n = poly->GetNumberOfPoints();
  vtkPointData* pd = poly->GetPointData();

  // Sort by id (the files written here are in id order already).
  vtkDataArray* id = require_array(pd, "id", 1, n, path);
  std::vector<std::int64_t> ids(static_cast<std::size_t>(n));
  if (auto* i64 = vtkTypeInt64Array::SafeDownCast(id))
    std::copy(i64->GetPointer(0), i64->GetPointer(0) + n, ids.begin());
  else
    for (vtkIdType i = 0; i < n; ++i)
      ids[static_cast<std::size_t>(i)] = static_cast<std::int64_t>(id->GetComponent(i, 0));
  std::vector<vtkIdType> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), vtkIdType{0});
  std::stable_sort(order.begin(), order.end(), [&](vtkIdType a, vtkIdType b) {
    return ids[static_cast<std::size_t>(a)] < ids[static_cast<std::size_t>(b)];
  });

  auto s = std::make_shared<sim::Snapshot>();
  if (n > 0) {
    if (!poly->GetPoints()) bad_file(path, "no points");
    vtkDataArray* xyz = poly->GetPoints()->GetData();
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
  read_field_data(poly->GetFieldData(), *s, path);
  return s;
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
  if (vtkNew<vtkXMLPolyDataReader> p; p->CanReadFile(path.c_str())) {
    r = p.Get();
    info.data_type = "PolyData";
  } else if (vtkNew<vtkXMLImageDataReader> i; i->CanReadFile(path.c_str())) {
    r = i.Get();
    info.data_type = "ImageData";
  } else {
    bad_file(path, "not a VTK XML PolyData or ImageData file");
  }
  run_reader(r, path, info.data_type.c_str());
  vtkDataSet* d = r->GetOutputAsDataSet();
  if (!d) bad_file(path, "no data set in the file");
  info.points = d->GetNumberOfPoints();
  info.cells = d->GetNumberOfCells();
  if (auto* poly = vtkPolyData::SafeDownCast(d)) info.vertex_cells = poly->GetNumberOfVerts();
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
  const std::string particles_file = index_name("particles", count_, ".vtp");
  const std::string gas_file = index_name("gas", count_, ".vti");
  const bool has_gas = !s.gas.empty();
  check_entry(s.time, particles_file, dir_ / "particles.pvd");

  write_vtp(s, dir_ / particles_file, options_, before_rename);
  if (has_gas) write_vti(s, dir_ / gas_file, options_, before_rename);

  // The series in memory change only once both .pvd files are on disk; after a failure the next
  // write() rewrites them whole, so a .pvd that got ahead is put right.
  std::vector<PvdEntry> particles = particle_entries_, gas = gas_entries_;
  particles.push_back({s.time, particles_file});
  write_pvd(dir_ / "particles.pvd", particles, before_rename);
  if (has_gas) {
    gas.push_back({s.time, gas_file});
    write_pvd(dir_ / "gas.pvd", gas, before_rename);
  }
  particle_entries_ = std::move(particles);
  gas_entries_ = std::move(gas);
  ++count_;
}

std::size_t VtkExporter::count() const { return count_; }

}  // namespace render
