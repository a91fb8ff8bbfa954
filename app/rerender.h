// `fluidbed render DIR`: frames (and a movie) again from the ParaView files of an earlier run,
// with other view options, without simulating. `fluidbed bench render`: the cost of a frame and
// of an export.
#pragma once

#include "sim/case.h"

#include "render/scene.h"

#include <filesystem>

namespace app {

struct RerenderOptions {
  std::filesystem::path run_dir;  // holds vtk/particles.pvd (and vtk/gas.pvd)
  std::filesystem::path out_dir;  // frames/ and movie.mp4 go here; empty: run_dir/rerender
  render::ViewOptions view;
  bool movie = true;
  int movie_fps = 25;
  bool progress = true;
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
