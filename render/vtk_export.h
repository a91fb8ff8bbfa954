// ParaView output: a Snapshot as VTK XML files (.vtu or .vtp particles, .vti gas) plus .pvd time
// series, the column geometry (column.vtp) and a ParaView state script, and the readers that load
// them back (`fluidbed render DIR`, initial states, tests). VTK-free header.
//
// Frame: the column frame of sim::Box (X depth D, Y width W, Z height H), metres. Every file is
// written under a temporary name in its own folder and renamed over the final name, so a killed
// run never leaves a half-written file under a final name and a .pvd only lists complete files.
// Errors (unwritable folder, full disk, missing or damaged file) throw std::runtime_error with
// the path in the message.
#pragma once

#include "sim/case.h"
#include "sim/initial_state.h"
#include "sim/output_choices.h"
#include "sim/snapshot.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace render {

struct ExportOptions {
  sim::VtkCompression compression =
      sim::VtkCompression::zlib;  // zlib at level 1; LZ4 at VTK's default setting
  sim::ParticleFormat particles = sim::ParticleFormat::vtu;  // of VtkExporter, write_particles
};

// ".vtu" or ".vtp".
const char* particle_extension(sim::ParticleFormat format);

// The time every file records for a snapshot (field data `time`, .pvd timestep): step * dt, exact
// for the step (the State's own time is a running sum of dt and drifts, 1.5199999999998652 for
// step 7600 at dt 2e-4); s.time when the snapshot does not know its dt (dt = 0).
double written_time(const sim::Snapshot& s);
// The time a .pvd series gives a snapshot, the users' clock: the time since the gas went on
// (time_since_gas_on, itself (step - gas-on step) * dt); without gas, written_time().
double series_time(const sim::Snapshot& s);

// Particles, in both formats: Float64 points, one vertex cell per particle (so ParaView shows
// them), point arrays id (Int64, the index in the snapshot), group (Int32), radius (Float64),
// velocity, angular_velocity, force (Float64, 3 components); field data time (written_time), step
// (Int64), angle_deg, inlet_velocity, box (one tuple lx, ly, lz), gravity (one tuple, m/s^2, column
// frame), time_since_gas_on (s, -1 before the gas goes on). Appended raw binary, UInt64 headers.
//
// .vtu: an UnstructuredGrid of VTK_VERTEX cells, the particle format of LIGGGHTS and Lethe.
void write_particles_vtu(const sim::Snapshot& s, const std::filesystem::path& path,
                         const ExportOptions& o);
// Particles [first, last) of s as one .vtu (ids first..last-1, the field data of the whole
// snapshot): the piece one rank writes of a partitioned .pvtu. write_particles_vtu is [0, size).
// Throws std::invalid_argument unless first <= last <= s.size().
void write_particles_vtu_piece(const sim::Snapshot& s, std::size_t first, std::size_t last,
                               const std::filesystem::path& path, const ExportOptions& o);
// .vtp: PolyData with one vertex cell per particle (the format of FluidBed before the .vtu).
void write_particles_vtp(const sim::Snapshot& s, const std::filesystem::path& path,
                         const ExportOptions& o);
// In the format o.particles, at path as given.
void write_particles(const sim::Snapshot& s, const std::filesystem::path& path,
                     const ExportOptions& o);

// Gas as ImageData of dimensions (2, ny+1, nz+1) points, spacing (lx, dy, dz), origin 0: one VTK
// cell per gas cell through the depth, cell id k * ny + j as in sim::GasField. Cell data eps,
// pressure, gas_velocity and drag (3 components, x = 0); the same field data as the .vtp. The 3-D
// gas (s.gas3 not empty): (nx+1, ny+1, nz+1) points, spacing (dx, dy, dz), cell id
// (k ny + j) nx + i, cell data eps, pressure and gas_velocity (all three components).
// Throws std::invalid_argument if the snapshot has no gas.
void write_gas_vti(const sim::Snapshot& s, const std::filesystem::path& path,
                   const ExportOptions& o);

// The column for ParaView, written once beside the series (column.vtp): PolyData of the 8 corners
// of the box [0, lx] x [0, ly] x [0, lz] (column frame), its 12 edges as lines and the distributor
// (the bottom face, Z = 0) as one polygon; cell data `part` (Int32: 0 an edge of the box, 1 the
// distributor), field data box.
void write_column_vtp(const sim::Box& box, const std::filesystem::path& path,
                      const ExportOptions& o);

// A ParaView Python script (open_in_paraview.py) that opens particles.pvd beside it as spheres of
// the `radius` array (Point Gaussian), gas.pvd (if there) and column.vtp (the box as lines, the
// distributor marked). `pvpython open_in_paraview.py`, or ParaView's Python shell (Run Script).
std::string paraview_script();
void write_paraview_script(const std::filesystem::path& path);

// Everything a particle file (.vtu or .vtp, told by its content) holds, particles sorted by id;
// gas and diagnostics left default; gravity and time_since_gas_on as written (older files lack
// them: default). Throws std::runtime_error naming the path and what is wrong.
std::shared_ptr<sim::Snapshot> read_particles_snapshot(const std::filesystem::path& path);
// A particle file written by FluidBed (.vtu or .vtp) as the table an initial state starts from
// (sim::place_particles): in the file's point order, row = the point index, source = the path.
// Needs the points and the point arrays id, group, radius, velocity, angular_velocity; throws
// std::runtime_error naming the path and the missing array, or saying the file is not FluidBed's.
sim::ParticleTable read_particles_vtk(const std::filesystem::path& path);
// The gas field of a .vti (the depth lx is the x spacing; it is not part of a GasField). A 3-D
// gas file (more than one cell along x) is read, without drag, as the slice of cells through the
// depth that holds x = slice_x (m from the back wall, clamped into the grid: what the run's
// output.slice_x showed), or as its depth average for slice_x < 0.
sim::GasField read_gas_vti(const std::filesystem::path& path, double slice_x = -1.0);

// What VTK's XML reader finds in a .vtu, .vtp or .vti (tests, diagnostics): the arrays with the
// VTK XML type names (Float64, Int32, Int64, ...) and their values.
struct VtkArrayInfo {
  std::string where;  // "point", "cell" or "field"
  std::string name;
  std::string type;
  int components = 0;
  std::int64_t tuples = 0;
  std::vector<double> values;  // tuple-major, converted to double; empty for string arrays
};
struct VtkFileInfo {
  std::string data_type;  // "UnstructuredGrid", "PolyData" or "ImageData"
  std::int64_t points = 0, cells = 0;
  std::int64_t vertex_cells = 0;  // PolyData: verts; UnstructuredGrid: cells of type VTK_VERTEX
  int dimensions[3] = {0, 0, 0};  // ImageData only
  double spacing[3] = {0, 0, 0}, origin[3] = {0, 0, 0};
  std::vector<VtkArrayInfo> arrays;  // in file order: point, cell, then field data
};
VtkFileInfo inspect_vtk_file(const std::filesystem::path& path);

// --- .pvd time series (VTK 9.1 has no writer for it) ---

struct PvdEntry {
  double time;       // s
  std::string file;  // relative to the .pvd's folder
};

// <VTKFile type="Collection" ...><Collection><DataSet timestep=".." group="" part="0" file=".."/>
// Starts empty; each add() rewrites the whole file atomically, times in shortest round-trip form.
class PvdSeries {
 public:
  explicit PvdSeries(std::filesystem::path pvd);
  void add(double time,
           std::string file_relative_to_pvd_dir);  // on a throw, entries() is unchanged
  const std::vector<PvdEntry>& entries() const;
  // Parsed with VTK's XML parser; throws with the path named on a missing or malformed file.
  static std::vector<PvdEntry> read(const std::filesystem::path& pvd);

 private:
  std::filesystem::path pvd_;
  std::vector<PvdEntry> entries_;
};

// One folder of series: particles_000000.vtu (or .vtp, ExportOptions::particles) ... with
// particles.pvd, and gas_000000.vti ... with gas.pvd for snapshots that have gas (a gas file has
// the index of its particle file); the .pvd times are series_time(). The first write also puts
// column.vtp and open_in_paraview.py there. A new exporter starts new series: files of an earlier
// run in the folder are overwritten as the indices come round, the .pvd files on the first write.
class VtkExporter {
 public:
  VtkExporter(std::filesystem::path dir, ExportOptions o);  // creates dir
  // Writes the next index: both data files, then both .pvd files. If it throws, count() and the
  // series are unchanged and the next write() retries the same index.
  void write(const sim::Snapshot& s);
  std::size_t count() const;
  const std::filesystem::path& dir() const { return dir_; }
  // Continues a series of `count` snapshots already in dir (a resumed run): keeps the first
  // `count` entries of particles.pvd and gas.pvd, removes the files of later ones (written after
  // the checkpoint), and writes the next index. Throws when fewer than `count` are there.
  void resume(std::size_t count);

  // Test seam: called with the temporary path just before each rename; a throw here simulates a
  // crash between write and rename.
  std::function<void(const std::filesystem::path& tmp)> before_rename;

 private:
  std::filesystem::path dir_;
  ExportOptions options_;
  std::size_t count_ = 0;
  bool column_written_ = false;  // column.vtp and open_in_paraview.py
  std::vector<PvdEntry> particle_entries_, gas_entries_;
};

}  // namespace render
