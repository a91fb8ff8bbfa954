// ParaView export: Snapshot -> .vtu / .vtp / .vti through VTK's XML writers, the column geometry,
// the hand-written .pvd collections and the series a run writes (VtkExporter). The readers are in
// vtk_import.cpp, the ParaView script's text in paraview_script.cpp.
//
// --- Helpers: atomic rename, writer settings ---
// --- Particles (.vtu, .vtp) ---
// --- Gas (.vti) ---
// --- Column (.vtp) ---
// --- .pvd series ---
// --- VtkExporter ---
#include "render/vtk_export.h"

#include "render/vtk_errors.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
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
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <stdexcept>
#include <system_error>

namespace render {

namespace {

namespace fs = std::filesystem;
using Hook = std::function<void(const fs::path&)>;
using detail::VtkErrors;

// --- Helpers: atomic rename, writer settings ---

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
    case sim::VtkCompression::none:
      w->SetCompressorTypeToNone();
      break;
    case sim::VtkCompression::zlib:
      w->SetCompressorTypeToZLib();
      w->SetCompressionLevel(1);  // level 5 costs ~15% more time for ~2% less size (toolchain.md)
      break;
    case sim::VtkCompression::lz4:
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

// The 3-D gas: nx x ny x nz cells of dx x dy x dz, eps, pressure and the gas velocity.
void write_vti3(const sim::Snapshot& s, const fs::path& path, const ExportOptions& o,
                const Hook& hook) {
  const sim::GasField3& g = s.gas3;
  if (g.nx <= 0 || g.ny <= 0 || g.nz <= 0) bad_snapshot(path, "3-D gas grid of no cells");
  const auto cells = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny) *
                     static_cast<std::size_t>(g.nz);
  const std::vector<double>* arrays[] = {&g.eps, &g.pressure, &g.ux, &g.uy, &g.uz};
  for (const auto* a : arrays)
    if (a->size() != cells) bad_snapshot(path, "gas arrays do not match the nx x ny x nz grid");
  vtkNew<vtkImageData> image;
  image->SetDimensions(g.nx + 1, g.ny + 1, g.nz + 1);
  image->SetSpacing(g.dx, g.dy, g.dz);
  image->SetOrigin(0, 0, 0);
  // VTK's cell id is i + nx (j + ny k): the 3-D gas's own numbering.
  vtkCellData* cd = image->GetCellData();
  cd->AddArray(scalar_array("eps", g.eps));
  cd->AddArray(scalar_array("pressure", g.pressure));
  cd->AddArray(vector_array("gas_velocity", g.ux, g.uy, g.uz));
  add_field_data(image, s);
  vtkNew<vtkXMLImageDataWriter> w;
  configure(w, o);
  w->SetInputData(image);
  run_writer(w, path, hook);
}

void write_vti(const sim::Snapshot& s, const fs::path& path, const ExportOptions& o,
               const Hook& hook) {
  if (!s.gas3.empty()) {
    write_vti3(s, path, o, hook);
    return;
  }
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

// --- Column (.vtp) ---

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

void write_paraview_script(const std::filesystem::path& path) {
  write_text(path, paraview_script(), nullptr);
}

void write_gas_vti(const sim::Snapshot& s, const std::filesystem::path& path,
                   const ExportOptions& o) {
  write_vti(s, path, o, nullptr);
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
    write_text(dir_ / "open_in_paraview.py", paraview_script(), before_rename);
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
