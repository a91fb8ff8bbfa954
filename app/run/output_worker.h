// OutputWorker: renders frames and writes ParaView files on its own thread, so that the
// simulation only pays for taking a snapshot. Snapshots are consumed in the order they were pushed
// and none is skipped; the queue is bounded, and a full queue makes push() wait (back-pressure), so
// memory stays bounded when output is slower than the simulation.
//
// The worker owns the headless GL context (made, used and destroyed on its thread).
#pragma once

#include "sim/case.h"
#include "sim/snapshot.h"

#include "render/scene.h"
#include "render/vtk_export.h"

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace app {

struct OutputPlan {
  std::filesystem::path frames_dir;  // PNG frames (frame_000000.png, ...); empty: no frames
  std::filesystem::path vtk_dir;     // .vtu (or .vtp)/.vti + .pvd; empty: no VTK files
  render::ViewOptions view;
  render::ExportOptions vtk;
  std::size_t queue_capacity = 4;  // snapshots waiting at most (each ~1.8 MB at 20,000 particles)
  int png_compression = 1;         // 0-9 (1: 25 ms a 1280x720 frame here, 4: 35 ms)
  // A resumed run continues its series: the first frame index and the VTK snapshots already
  // written (frames and .pvd entries from later indices are removed).
  std::size_t first_frame = 0;
  std::size_t first_vtk = 0;
};

struct OutputStats {
  std::size_t frames = 0, vtk_files = 0;  // written
  double render_seconds = 0;              // worker: drawing + readback
  double png_seconds = 0;                 // worker: PNG encoding and writing
  double vtk_seconds = 0;                 // worker: .vtu/.vtp/.vti/.pvd writing
  double wait_seconds = 0;                // producer: blocked on a full queue
  double first_frame_seconds = 0;         // context + shader set-up in the first frame
};

class OutputWorker {
 public:
  explicit OutputWorker(OutputPlan plan);
  ~OutputWorker();  // finishes (drains the queue); errors are dropped here: call finish() first
  OutputWorker(const OutputWorker&) = delete;
  OutputWorker& operator=(const OutputWorker&) = delete;

  // Queues a snapshot for a frame and/or VTK files. Waits while the queue is full. Rethrows an
  // error of the worker (it stops at its first error; what it wrote before stays).
  void push(std::shared_ptr<const sim::Snapshot> snapshot, bool frame, bool vtk);
  // Waits until everything queued is written (the thread goes on); rethrows a worker error.
  void drain();
  // Writes everything queued, stops the thread, rethrows a worker error. Idempotent.
  void finish();
  OutputStats stats() const;
  const OutputPlan& plan() const { return plan_; }

 private:
  struct Job {
    std::shared_ptr<const sim::Snapshot> snapshot;
    bool frame, vtk;
  };
  void run();

  OutputPlan plan_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  bool closing_ = false, busy_ = false;
  std::exception_ptr error_;
  OutputStats stats_;
  std::thread thread_;
};

// The view and export options of a case's [output] section.
render::ViewOptions view_options(const sim::Case& setup);
render::ExportOptions export_options(const sim::OutputConfig& output);
// A run's plan: out/frames when output.frame_every > 0, out/vtk when output.vtk_every > 0.
OutputPlan output_plan(const sim::Case& setup, const std::filesystem::path& out_dir);

// The output cadence: DEM steps between output times `every` s apart at time step dt,
// round(every / dt) and at least 1; 0 when every <= 0 (no such output).
std::int64_t output_steps(double every, double dt);

// The PNG frame name of index k: frame_000123.png.
std::string frame_name(std::size_t k);

// Assembles DIR/frame_%06d.png into an H.264 MP4 at fps frames per second with ffmpeg (written to
// a temporary name, then renamed). Returns "" on success, else a message saying what to do.
std::string make_movie(const std::filesystem::path& frames_dir, const std::filesystem::path& mp4,
                       int fps);

}  // namespace app
