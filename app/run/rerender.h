// `fluidbed render DIR`: frames (and a movie) again from the ParaView files of an earlier run,
// with other view options, without simulating. `fluidbed bench render`: the cost of a frame and
// of an export.
#pragma once

#include "sim/analysis/bubbles.h"
#include "sim/case.h"

#include "render/scene.h"

#include <filesystem>
#include <optional>

namespace app {

struct RerenderOptions {
  std::filesystem::path run_dir;  // holds vtk/particles.pvd (and vtk/gas.pvd)
  std::filesystem::path out_dir;  // frames/ and movie.mp4 go here; empty: run_dir/rerender
  // The run's summary.json supplies the tracer groups' names and, unless view_height or slice_x is
  // given, the view height and the slice through the depth of its case.
  render::ViewOptions view;
  std::optional<double> view_height;  // m; 0 = the whole column
  std::optional<double> slice_x;      // m from the back wall: a 3-D gas's slice; < 0 = the average
  bool movie = true;
  int movie_fps = 25;
  bool progress = true;
};

// What a rerender draws: options.view with what the run's own case gives (its tracer groups' names
// and, unless options.view_height is set, its output.view_height) and the slice of a 3-D gas
// (options.slice_x, else the case's output.slice_x), read from the resolved case in
// DIR/summary.json. A run without one (or an unreadable one: a warning) keeps "group k", the whole
// column and the depth average.
struct RunView {
  render::ViewOptions view;
  double slice_x = -1.0;
};
RunView run_view(const RerenderOptions& options);

// The bubble tracks a rerender draws, as a run's own frames do: the bubble tracker fed each
// frame's gas (the run's 2-D view) with the bed height measured from its particles
// (sim::bed_profile), each frame given the paths of the bubbles seen in it. A frame whose radii,
// heights or box give no bed height (a crafted file), or that the tracker refuses, ends the
// tracking with a warning, not the rerender.
class FrameTracks {
 public:
  explicit FrameTracks(double bubble_eps);  // 0: no tracks
  void add(sim::Snapshot& frame);           // sets frame.bubble_paths
  bool tracking() const { return tracker_.has_value(); }

 private:
  std::optional<sim::BubbleTracker> tracker_;
};

// Returns the exit code: 0 done, 2 nothing to render (the message names what is missing).
int rerender(const RerenderOptions& options);

struct RenderBenchOptions {
  int frames = 10;  // timed frames per row (after one untimed first frame)
  bool json = false;
};

// 20,000 particles (the case's count) poured into the case's column with its gas field: ms per
// frame (render, PNG) at 1280x720 and 640x360 on each backend, and ms per export snapshot.
int bench_render(const sim::Case& setup, const RenderBenchOptions& options);

}  // namespace app
