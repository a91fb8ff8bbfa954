#include "app/run/rerender.h"

#include "sim/clock.h"
#include "sim/diagnostics.h"
#include "sim/run_start.h"
#include "sim/snapshot.h"
#include "sim/step.h"

#include "render/vtk_export.h"

#include "app/run/output_files.h"
#include "app/run/output_worker.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <stdexcept>
#include <unistd.h>

namespace app {

namespace fs = std::filesystem;

namespace {
using sim::Clock;

// The bed height of a frame from its particles, as a run measures it (docs/model.md section
// 5.1); NaN where the file's radii, heights or box cannot give one.
double frame_bed_height(const sim::Snapshot& s) {
  const sim::Box& b = s.box;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (s.size() == 0 || s.radius.size() != s.size() || s.z.size() != s.size()) return nan;
  if (!(b.lx > 0 && b.ly > 0 && b.lz > 0 && std::isfinite(b.lx * b.ly * b.lz))) return nan;
  double r_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!(s.radius[i] > 0) || !std::isfinite(s.radius[i]) || !std::isfinite(s.z[i])) return nan;
    r_min = std::min(r_min, s.radius[i]);
  }
  if (b.lz / r_min > 1e6) return nan;  // slabs of the smallest radius: a million at most
  return sim::bed_profile(s.z, s.radius, b).height;
}

}  // namespace

FrameTracks::FrameTracks(double bubble_eps) {
  if (bubble_eps > 0 && bubble_eps <= 1) {
    sim::BubbleTrackerSettings settings;
    settings.bubble_eps = bubble_eps;
    tracker_.emplace(settings);
  }
}

void FrameTracks::add(sim::Snapshot& frame) {
  if (!tracker_ || frame.gas.empty()) return;
  const double t = frame.time_since_gas_on >= 0 ? frame.time_since_gas_on : frame.time;
  const double bed = frame_bed_height(frame);
  try {
    if (!std::isfinite(bed))
      throw std::invalid_argument("no bed height from the particles' radii, heights or box");
    tracker_->add(t, frame.gas, bed, frame.angle_deg, frame.box.ly);
    frame.bubble_paths = sim::live_paths(*tracker_);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "warning: bubble tracks stop at t = %.4f s: %s\n", t, e.what());
    tracker_.reset();
  }
}

RunView run_view(const RerenderOptions& options) {
  RunView out;
  out.view = options.view;
  out.view.view_height = options.view_height.value_or(0.0);
  out.slice_x = options.slice_x.value_or(-1.0);
  std::ifstream in(options.run_dir / "summary.json");
  if (!in) return out;
  try {
    const nlohmann::json summary = nlohmann::json::parse(in);
    const sim::Case run = sim::load_case_string(summary.at("case_toml").get<std::string>());
    out.view.group_names = sim::tracer_group_names(run);
    if (!options.view_height) out.view.view_height = run.output.view_height;
    if (!options.slice_x) out.slice_x = run.output.slice_x;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warning: %s: no case read (%s); tracer groups are named by number\n",
                 (options.run_dir / "summary.json").c_str(), e.what());
  }
  return out;
}

int rerender(const RerenderOptions& options) {
  const fs::path vtk = options.run_dir / "vtk";
  const fs::path particles_pvd = vtk / "particles.pvd";
  if (!fs::exists(particles_pvd)) {
    std::fprintf(stderr,
                 "error: %s not found: `fluidbed render` needs the ParaView files of a run; run "
                 "the case with output.vtk_every > 0 (e.g. --set output.vtk_every=0.01)\n",
                 particles_pvd.c_str());
    return 2;
  }
  const std::vector<render::PvdEntry> entries = render::PvdSeries::read(particles_pvd);
  if (entries.empty()) {
    std::fprintf(stderr, "error: %s lists no files\n", particles_pvd.c_str());
    return 2;
  }
  std::map<double, std::string> gas_files;  // by time
  if (fs::exists(vtk / "gas.pvd"))
    for (const auto& e : render::PvdSeries::read(vtk / "gas.pvd")) gas_files[e.time] = e.file;

  const fs::path out = options.out_dir.empty() ? options.run_dir / "rerender" : options.out_dir;
  const fs::path frames = out / "frames";
  fs::remove_all(frames);
  fs::create_directories(frames);
  const RunView view = run_view(options);
  render::Scene scene(view.view);
  FrameTracks tracks(view.view.bubble_eps);
  ProgressLine line("render", entries.back().time - entries.front().time, options.progress);
  const auto t0 = Clock::now();
  for (std::size_t k = 0; k < entries.size(); ++k) {
    auto snapshot = render::read_particles_snapshot(vtk / entries[k].file);  // .vtu or .vtp
    if (const auto g = gas_files.find(entries[k].time); g != gas_files.end())
      snapshot->gas = render::read_gas_vti(vtk / g->second, view.slice_x);
    tracks.add(*snapshot);
    // Level 1, as a run writes its frames (25 ms a 1280x720 frame against 35 ms at level 4).
    render::write_png(scene.render(*snapshot), frames / frame_name(k), 1);
    line.update(entries[k].time - entries.front().time, 0);
  }
  line.finish();
  std::fprintf(stderr, "rendered %zu frames into %s in %.1f s (%s, %dx%d)\n", entries.size(),
               frames.c_str(), sim::seconds_since(t0),
               std::string(render::backend_name(options.view.backend)).c_str(), options.view.width,
               options.view.height);
  if (options.movie) {
    const std::string problem = make_movie(frames, out / "movie.mp4", options.movie_fps);
    if (problem.empty())
      std::fprintf(stderr, "movie: %s\n", (out / "movie.mp4").c_str());
    else
      std::fprintf(stderr, "movie: %s\n", problem.c_str());
  }
  return 0;
}

int bench_render(const sim::Case& setup, const RenderBenchOptions& options) {
  // A poured (not settled) bed of the case's particles with its gas field: a realistic frame.
  sim::RunStartOptions poured;
  poured.settle = false;
  sim::State state = sim::start_run(setup, poured).state;
  // 0.05 s of the falling cloud: moving particles and a gas field, as in a run (a bed at rest
  // would flatter the compression of the velocity and force arrays).
  for (int k = 0; k < 250; ++k) sim::step(state);
  const auto snapshot = sim::take_snapshot(state);
  const fs::path tmp =
      fs::temp_directory_path() / ("fluidbed_bench_render_" + std::to_string(::getpid()));
  fs::create_directories(tmp);

  nlohmann::json rows = nlohmann::json::array();
  if (!options.json)
    std::printf("# bench render: %zu particles, gas %s, %d timed frames per row\n",
                snapshot->size(), snapshot->gas.empty() ? "off" : "on", options.frames);
  if (!options.json)
    std::printf("%-8s %-10s %10s %10s %14s %14s %14s\n", "backend", "size", "first ms", "render ms",
                "png ms (lvl 4)", "png ms (lvl 1)", "frame total ms");
  for (const auto backend : {sim::RenderBackend::osmesa, sim::RenderBackend::egl}) {
    for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{640, 360}}) {
      render::ViewOptions view = view_options(setup);
      view.backend = backend;
      view.width = w;
      view.height = h;
      auto t0 = Clock::now();
      render::Scene scene(view);
      render::Image image = scene.render(*snapshot);
      const double first = sim::seconds_since(t0);
      double render_s = 0, png_s = 0, png1_s = 0;
      for (int k = 0; k < options.frames; ++k) {
        t0 = Clock::now();
        image = scene.render(*snapshot);
        render_s += sim::seconds_since(t0);
        t0 = Clock::now();
        render::write_png(image, tmp / "frame.png");
        png_s += sim::seconds_since(t0);
        t0 = Clock::now();
        render::write_png(image, tmp / "frame1.png", 1);
        png1_s += sim::seconds_since(t0);
      }
      const double r = 1e3 * render_s / options.frames, p = 1e3 * png_s / options.frames;
      const double p1 = 1e3 * png1_s / options.frames;
      rows.push_back({{"kind", "frame"},
                      {"backend", render::backend_name(backend)},
                      {"width", w},
                      {"height", h},
                      {"first_frame_ms", 1e3 * first},
                      {"render_ms", r},
                      {"png_ms", p},
                      {"png_level1_ms", p1},
                      {"frame_ms", r + p}});
      if (!options.json)
        std::printf("%-8s %4dx%-5d %10.1f %10.1f %14.1f %14.1f %14.1f\n",
                    std::string(render::backend_name(backend)).c_str(), w, h, 1e3 * first, r, p, p1,
                    r + p);
    }
  }
  if (!options.json)
    std::printf("\n%-12s %14s %12s %12s\n", "compression", "export ms", "vtp MB", "vti MB");
  for (const auto& [name, c] :
       {std::pair{"zlib", sim::VtkCompression::zlib}, std::pair{"lz4", sim::VtkCompression::lz4},
        std::pair{"none", sim::VtkCompression::none}}) {
    render::VtkExporter exporter(tmp / name, {c});
    exporter.write(*snapshot);  // untimed: creates the folder, first .pvd
    const auto t0 = Clock::now();
    for (int k = 0; k < options.frames; ++k) exporter.write(*snapshot);
    const double ms = 1e3 * sim::seconds_since(t0) / options.frames;
    const auto size_of = [&](const char* file) {
      std::error_code ec;
      const auto bytes = fs::file_size(tmp / name / file, ec);
      return ec ? 0.0 : static_cast<double>(bytes) / 1e6;
    };
    const double vtp = size_of("particles_000000.vtp"), vti = size_of("gas_000000.vti");
    rows.push_back({{"kind", "export"},
                    {"compression", name},
                    {"export_ms", ms},
                    {"vtp_mb", vtp},
                    {"vti_mb", vti}});
    if (!options.json) std::printf("%-12s %14.1f %12.3f %12.3f\n", name, ms, vtp, vti);
  }
  fs::remove_all(tmp);
  if (options.json) {
    nlohmann::json j = {{"bench", "render"},
                        {"particles", snapshot->size()},
                        {"gas", !snapshot->gas.empty()},
                        {"frames_per_row", options.frames},
                        {"rows", rows}};
    std::cout << j.dump(2) << "\n";
  }
  return 0;
}

}  // namespace app
