// fluidbed render DIR: frames and a movie again from a run's ParaView files, with other view
// options (no simulation; app/run/rerender.h).
#include "app/cli/command.h"
#include "app/run/rerender.h"

#include <cstdio>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>

namespace app::cli {

namespace {

struct RenderArgs {
  RerenderOptions options;
  std::string resolution = "1280x720";
  bool no_map = false;
};

// The case-file spelling of each value (sim::name_of) -> the value: what --colour-by, --view and
// --backend accept, so the command line and the case files spell a choice one way.
template <class E>
std::map<std::string, E> spelled(std::initializer_list<E> values) {
  std::map<std::string, E> m;
  for (E v : values) m.emplace(std::string(sim::name_of(v)), v);
  return m;
}

// Adds an option that takes one of `values` by its case-file spelling; the default shown is
// the spelling of the value it starts with.
template <class E>
void add_choice(CLI::App& c, const char* name, E& value, std::initializer_list<E> values,
                const char* what) {
  std::string names;
  for (E v : values) names += (names.empty() ? "" : "|") + std::string(sim::name_of(v));
  const std::map<std::string, E> m = spelled(values);
  // The spelling becomes the value (CLI11 reads an enum from its number); anything else is
  // refused naming the spellings.
  const auto to_value = [m, names](std::string& text) -> std::string {
    const auto it = m.find(text);
    if (it == m.end()) return "'" + text + "' is not one of " + names;
    text = std::to_string(static_cast<int>(it->second));
    return {};
  };
  c.add_option(name, value, what)
      ->transform(CLI::Validator(to_value, ""))
      ->type_name(names)
      ->default_str(std::string(sim::name_of(value)));
}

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
  add_choice(*c, "--colour-by", o.view.colour_by,
             {sim::ColourMode::group, sim::ColourMode::speed, sim::ColourMode::vertical_velocity},
             "group | speed | vertical_velocity");
  add_choice(*c, "--view", o.view.frame, {sim::ViewMode::lab, sim::ViewMode::column},
             "lab (tilted, gravity down) | column (upright)");
  add_choice(*c, "--backend", o.view.backend, {sim::RenderBackend::osmesa, sim::RenderBackend::egl},
             "osmesa | egl");
  c->add_option("--resolution", a->resolution, "WIDTHxHEIGHT in pixels")->capture_default_str();
  c->add_flag("--no-map", a->no_map, "No void-fraction map");
  c->add_option("--bubble-eps", o.view.bubble_eps, "Bubble outline level (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.999));
  c->add_option("--view-height", o.view_height,
                "m of the column drawn above the distributor (0: all; default: the "
                "run's output.view_height)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--slice-x", o.slice_x,
                "m from the back wall: the slice of a 3-D gas the void map shows (-1: the depth "
                "average; default: the run's output.slice_x)");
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
