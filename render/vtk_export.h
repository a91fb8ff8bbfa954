// ParaView output: a Snapshot as VTK XML files (.vtp particles, .vti gas) plus .pvd time series,
// and the readers that load them back (`fluidbed render DIR`, tests). VTK-free header.
//
// Frame: the column frame of sim::Box (X depth D, Y width W, Z height H), metres. Every file is
// written under a temporary name in its own folder and renamed over the final name, so a killed
// run never leaves a half-written file under a final name and a .pvd only lists complete files.
// Errors (unwritable folder, full disk, missing or damaged file) throw std::runtime_error with
// the path in the message.
#pragma once

#include "sim/snapshot.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace render {

enum class Compression { none, zlib, lz4 };

struct ExportOptions {
  Compression compression = Compression::zlib;  // zlib at level 1; LZ4 at VTK's default setting
};

// Particles as PolyData: Float64 points, one vertex cell per particle (so ParaView shows them),
// point arrays id (Int64, the index in the snapshot), group (Int32), radius (Float64), velocity,
// angular_velocity, force (Float64, 3 components); field data time, step (Int64), angle_deg,
// inlet_velocity, box (one tuple lx, ly, lz). Appended raw binary, UInt64 headers.
void write_particles_vtp(const sim::Snapshot& s, const std::filesystem::path& path,
                         const ExportOptions& o);

// Gas as ImageData of dimensions (2, ny+1, nz+1) points, spacing (lx, dy, dz), origin 0: one VTK
// cell per gas cell through the depth, cell id k * ny + j as in sim::GasField. Cell data eps,
// pressure, gas_velocity and drag (3 components, x = 0); the same field data as the .vtp.
// Throws std::invalid_argument if the snapshot has no gas.
void write_gas_vti(const sim::Snapshot& s, const std::filesystem::path& path,
                   const ExportOptions& o);

// Everything the .vtp holds, particles sorted by id; gas and diagnostics left default.
std::shared_ptr<sim::Snapshot> read_particles_vtp(const std::filesystem::path& path);
// The gas field of a .vti (the depth lx is the x spacing; it is not part of a GasField).
sim::GasField read_gas_vti(const std::filesystem::path& path);

// What VTK's XML reader finds in a .vtp or .vti (tests, diagnostics): the arrays with the VTK XML
// type names (Float64, Int32, Int64, ...) and their values.
struct VtkArrayInfo {
  std::string where;  // "point", "cell" or "field"
  std::string name;
  std::string type;
  int components = 0;
  std::int64_t tuples = 0;
  std::vector<double> values;  // tuple-major, converted to double; empty for string arrays
};
struct VtkFileInfo {
  std::string data_type;  // "PolyData" or "ImageData"
  std::int64_t points = 0, cells = 0, vertex_cells = 0;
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

// One folder of series: particles_000000.vtp ... with particles.pvd, and gas_000000.vti ... with
// gas.pvd for snapshots that have gas (a gas file has the index of its particle file). A new
// exporter starts new series: files of an earlier run in the folder are overwritten as the
// indices come round, the .pvd files on the first write.
class VtkExporter {
 public:
  VtkExporter(std::filesystem::path dir, ExportOptions o);  // creates dir
  // Writes the next index: both data files, then both .pvd files. If it throws, count() and the
  // series are unchanged and the next write() retries the same index.
  void write(const sim::Snapshot& s);
  std::size_t count() const;
  const std::filesystem::path& dir() const { return dir_; }

  // Test seam: called with the temporary path just before each rename; a throw here simulates a
  // crash between write and rename.
  std::function<void(const std::filesystem::path& tmp)> before_rename;

 private:
  std::filesystem::path dir_;
  ExportOptions options_;
  std::size_t count_ = 0;
  std::vector<PvdEntry> particle_entries_, gas_entries_;
};

}  // namespace render
