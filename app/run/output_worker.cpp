#include "app/run/output_worker.h"

#include "sim/clock.h"
#include "sim/step.h"

#include "app/run/process.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace app {

namespace {
using sim::Clock;
}  // namespace

render::ViewOptions view_options(const sim::Case& setup) {
  const sim::OutputConfig& o = setup.output;
  render::ViewOptions v;
  v.group_names = sim::tracer_group_names(setup);
  v.width = o.width;
  v.height = o.height;
  v.colour_by = o.colour_by;
  v.frame = o.view;
  v.voidage_map = o.voidage_map;
  v.view_height = o.view_height;
  v.bubble_eps = o.bubble_eps;
  v.backend = o.backend;
  return v;
}

render::ExportOptions export_options(const sim::OutputConfig& o) {
  render::ExportOptions e;
  e.compression = o.vtk_compression;
  e.particles = o.particle_format;
  return e;
}

std::int64_t output_steps(double every, double dt) {
  return every > 0 ? std::max<std::int64_t>(1, std::llround(every / dt)) : 0;
}

OutputPlan output_plan(const sim::Case& setup, const std::filesystem::path& out_dir) {
  OutputPlan plan;
  if (setup.output.frame_every > 0) plan.frames_dir = out_dir / "frames";
  if (setup.output.vtk_every > 0) plan.vtk_dir = out_dir / "vtk";
  plan.view = view_options(setup);
  plan.vtk = export_options(setup.output);
  return plan;
}

std::string frame_name(std::size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06zu.png", k);
  return name;
}

OutputWorker::OutputWorker(OutputPlan plan) : plan_(std::move(plan)) {
  if (!plan_.frames_dir.empty()) {
    std::filesystem::create_directories(plan_.frames_dir);
    // A resumed run: frames after its checkpoint go (they are rendered again).
    std::error_code error;
    for (std::size_t k = plan_.first_frame;; ++k) {
      if (!std::filesystem::remove(plan_.frames_dir / frame_name(k), error)) break;
    }
  }
  if (plan_.queue_capacity < 1) plan_.queue_capacity = 1;
  thread_ = std::thread([this] { run(); });
}

OutputWorker::~OutputWorker() {
  try {
    finish();
  } catch (...) {  // reported by finish() to a caller that asked
  }
}

void OutputWorker::push(std::shared_ptr<const sim::Snapshot> snapshot, bool frame, bool vtk) {
  frame = frame && !plan_.frames_dir.empty();
  vtk = vtk && !plan_.vtk_dir.empty();
  if (!frame && !vtk) return;
  std::unique_lock lock(mutex_);
  if (error_) std::rethrow_exception(error_);
  if (closing_) throw std::logic_error("OutputWorker::push after finish");
  const auto t0 = Clock::now();
  changed_.wait(lock, [&] { return queue_.size() < plan_.queue_capacity || error_; });
  stats_.wait_seconds += sim::seconds_since(t0);
  if (error_) std::rethrow_exception(error_);
  queue_.push_back({std::move(snapshot), frame, vtk});
  changed_.notify_all();
}

void OutputWorker::drain() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return (queue_.empty() && !busy_) || error_; });
  if (error_) std::rethrow_exception(error_);
}

void OutputWorker::finish() {
  {
    std::unique_lock lock(mutex_);
    closing_ = true;
    changed_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
  std::unique_lock lock(mutex_);
  if (error_) {
    auto e = error_;
    error_ = nullptr;  // report once
    std::rethrow_exception(e);
  }
}

OutputStats OutputWorker::stats() const {
  std::unique_lock lock(mutex_);
  return stats_;
}

void OutputWorker::run() {
  std::optional<render::Scene> scene;  // made on first use, on this thread
  std::optional<render::VtkExporter> exporter;
  try {
    for (;;) {
      Job job;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
        if (queue_.empty()) break;  // closing and drained
        job = std::move(queue_.front());
        queue_.pop_front();
        busy_ = true;
        changed_.notify_all();  // room for the producer
      }
      const sim::Snapshot& s = *job.snapshot;
      double render_s = 0, png_s = 0, vtk_s = 0, first_s = 0;
      if (job.frame) {
        auto t0 = Clock::now();
        const bool first = !scene.has_value();
        if (first) scene.emplace(plan_.view);
        const render::Image image = scene->render(s);
        render_s = sim::seconds_since(t0);
        if (first) first_s = render_s;
        t0 = Clock::now();
        std::size_t index;
        {
          std::unique_lock lock(mutex_);
          index = plan_.first_frame + stats_.frames;
        }
        render::write_png(image, plan_.frames_dir / frame_name(index), plan_.png_compression);
        png_s = sim::seconds_since(t0);
      }
      if (job.vtk) {
        const auto t0 = Clock::now();
        if (!exporter) {
          exporter.emplace(plan_.vtk_dir, plan_.vtk);
          if (plan_.first_vtk > 0) exporter->resume(plan_.first_vtk);
        }
        exporter->write(s);
        vtk_s = sim::seconds_since(t0);
      }
      std::unique_lock lock(mutex_);
      stats_.frames += job.frame ? 1 : 0;
      stats_.vtk_files += job.vtk ? 1 : 0;
      stats_.render_seconds += render_s;
      stats_.png_seconds += png_s;
      stats_.vtk_seconds += vtk_s;
      if (first_s > 0) stats_.first_frame_seconds = first_s;
      busy_ = false;
      changed_.notify_all();  // drain() waits for this
    }
  } catch (...) {
    std::unique_lock lock(mutex_);
    error_ = std::current_exception();
    queue_.clear();
    changed_.notify_all();
  }
}

std::string make_movie(const std::filesystem::path& frames_dir, const std::filesystem::path& mp4,
                       int fps) {
  if (find_program("ffmpeg").empty())
    return "ffmpeg is not installed, so there is no movie; the frames are in " +
           frames_dir.string() + " (install ffmpeg: scripts/setup-debian.sh, then `ffmpeg " +
           "-framerate " + std::to_string(fps) + " -i frame_%06d.png -c:v libx264 -pix_fmt " +
           "yuv420p movie.mp4` in that folder)";
  const std::filesystem::path dir = mp4.parent_path();
  const std::filesystem::path tmp = dir / (mp4.stem().string() + ".tmp.mp4");
  const std::filesystem::path log = dir / (mp4.stem().string() + ".ffmpeg.log");
  // No shell: the paths reach ffmpeg as they are, whatever they hold. A relative path gets a "./"
  // (one starting with '-' would read as an option), a '%' in the folder of the frames is doubled
  // (the image2 pattern's literal percent).
  const auto file_arg = [](const std::filesystem::path& p) {
    return (p.is_relative() ? std::filesystem::path(".") / p : p).string();
  };
  std::string frames;
  for (const char c : file_arg(frames_dir / ""))
    frames += c == '%' ? std::string("%%") : std::string(1, c);
  frames += "frame_%06d.png";
  // Even width and height (yuv420p needs them); no audio; quiet unless it fails.
  // clang-format off
  const std::vector<std::string> argv = {
      "ffmpeg", "-y", "-nostdin", "-loglevel", "error", "-framerate", std::to_string(fps),
      "-i", frames, "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264",
      "-pix_fmt", "yuv420p", "-an", file_arg(tmp)};
  // clang-format on
  std::error_code ignored;
  if (const int status = run_process(argv, log); status != 0) {
    std::filesystem::remove(tmp, ignored);
    return "ffmpeg failed (exit status " + std::to_string(status) + ") to make " + mp4.string() +
           " from " + frames_dir.string() + "; its output is in " + log.string() +
           " (command: " + command_line(argv) + ")";
  }
  std::filesystem::remove(log, ignored);  // empty at -loglevel error
  std::filesystem::rename(tmp, mp4);
  return "";
}

}  // namespace app
