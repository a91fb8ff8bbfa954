// fluidbed render DIR: frames and a movie again from a run's ParaView files, with other view
// options (no simulation; app/run/rerender.h).
#include "app/cli/command.h"
#include "app/run/rerender.h"

#include <cstdio>
#include <map>
#include <memory>

namespace app::cli {

namespace {

struct RenderArgs {
  RerenderOptions options;
  std::string colour = "group", view = "lab", backend = "osmesa", resolution = "1280x720";
  bool no_map = false;
};

int run_render(RenderArgs& a) {
  int w = 0, h = 0;
  char x = 0;
  if (std::sscanf(a.resolution.c_str(), "%d%c%d", &w, &x, &h) != 3 || x != 'x' || w < 16 ||
      h < 16 || w > 7680 || h > 7680) {
    std::fprintf(stderr,
                 "error: --resolution %s: expected WIDTHxHEIGHT, each 16..7680 (e.g. 640x360)\n",
                 a.resolution.c_str());
    return 2;
  }
  render::ViewOptions& view = a.options.view;
  view.width = w;
  view.height = h;
  const std::map<std::string, render::ColourBy> colours = {
      {"group", render::ColourBy::group},
      {"speed", render::ColourBy::speed},
      {"vertical_velocity", render::ColourBy::vertical_velocity}};
  view.colour_by = colours.at(a.colour);
  view.frame = a.view == "lab" ? render::ViewFrame::lab : render::ViewFrame::column;
  view.backend = a.backend == "egl" ? render::Backend::egl : render::Backend::osmesa;
  view.voidage_map = !a.no_map;
  return rerender(a.options);
}

}  // namespace

void add_render(CLI::App& cli, Commands& out) {
  auto a = std::make_shared<RenderArgs>();
  RerenderOptions& o = a->options;
  CLI::App* c = cli.add_subcommand(
      "render", "Render frames and a movie again from a run's vtk/ files (no simulation)");
  c->add_option("dir", o.run_dir, "Output folder of a run (holds vtk/)")
      ->required()
      ->check(CLI::ExistingDirectory);
  c->add_option("--out", o.out_dir, "Where frames/ and movie.mp4 go (default DIR/rerender)");
  c->add_option("--colour-by", a->colour, "group | speed | vertical_velocity")
      ->check(CLI::IsMember({"group", "speed", "vertical_velocity"}))
      ->capture_default_str();
  c->add_option("--view", a->view, "lab (tilted, gravity down) | column (upright)")
      ->check(CLI::IsMember({"lab", "column"}))
      ->capture_default_str();
  c->add_option("--backend", a->backend, "osmesa | egl")
      ->check(CLI::IsMember({"osmesa", "egl"}))
      ->capture_default_str();
  c->add_option("--resolution", a->resolution, "WIDTHxHEIGHT in pixels")->capture_default_str();
  c->add_flag("--no-map", a->no_map, "No void-fraction map");
  c->add_option("--bubble-eps", o.view.bubble_eps, "Bubble outline level (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.999));
  c->add_option("--view-height", o.view_height,
                "m of the column drawn above the distributor (0: all; default: the "
                "run's output.view_height)")
      ->check(CLI::NonNegativeNumber);
  c->add_flag("--three-d", o.view.three_d, "Perspective view instead of the front view");
  c->add_option("--azimuth", o.view.azimuth_deg, "3-D camera azimuth, degrees");
  c->add_option("--elevation", o.view.elevation_deg, "3-D camera elevation, degrees");
  c->add_option("--fps", o.movie_fps, "Movie frames per second")
      ->capture_default_str()
      ->check(CLI::Range(1, 120));
  c->add_flag("!--no-movie", o.movie, "Frames only");
  c->add_flag("!--no-progress", o.progress, "No progress line");
  out.push_back({c, [a] { return run_render(*a); }});
}

}  // namespace app::cli
