// Scene: the VTK picture of one sim::Snapshot, rendered offscreen into an RGBA image.
//
// What is drawn (column frame: X depth, Y across with Y = 0 the upper wall, Z up the column):
//   - the particles as sphere splats of their true radius, seen along X, coloured by tracer group
//     (legend), speed or vertical velocity (colour bar);
//   - beside them the gas void fraction as a map of the gas cells (colour bar), with the bubbles
//     outlined by the iso-line eps = bubble_eps on both panels;
//   - the column outline and the distributor; a caption (time, U, angle) and a scale bar.
// In the lab frame the column is drawn tilted by its angle with gravity pointing down the picture;
// in the column frame it stands upright and an arrow shows gravity.
//
// A Scene owns its headless GL context: make it, use it and destroy it on one thread.
#pragma once

#include "sim/output_choices.h"
#include "sim/snapshot.h"

#include "render/headless_context.h"
#include "render/image.h"
#include "render/png_file.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace render {

struct ViewOptions {
  int width = 1280, height = 720;  // pixels
  sim::ColourMode colour_by = sim::ColourMode::group;
  sim::ViewMode frame = sim::ViewMode::lab;
  bool voidage_map = true;   // the void-fraction panel beside the particles
  double bubble_eps = 0.8;   // outline level; <= 0 or >= 1: no outlines
  double speed_max = 0;      // m/s, top of the speed / velocity colour bar; 0 = from the snapshot
  bool three_d = false;      // perspective view that can orbit, instead of the front view
  double azimuth_deg = 0;    // 3-D camera orbit about the lab vertical, degrees
  double elevation_deg = 0;  // 3-D camera elevation, degrees
  double zoom = 1;           // > 1 magnifies
  // m of the column drawn above the distributor: the particles, gas cells and walls above are
  // left out and the picture is laid out for what remains; 0 (or the column's height) = all.
  double view_height = 0;
  bool caption = true;  // time, U, angle, scale bar, legend / colour bars
  // The legend's name of each tracer group ("lower half at start", ...; sim::tracer_group_names);
  // "group g" where none is given.
  std::vector<std::string> group_names;
  sim::RenderBackend backend = sim::RenderBackend::osmesa;
};

// Where things land in the image: pixel position (x right, y down from the top) of a point in
// the column frame, for tests and overlays. Valid after render().
struct PixelPoint {
  double x = 0, y = 0;
};

class Scene {
 public:
  explicit Scene(const ViewOptions& options);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  void set_options(const ViewOptions& options);  // a new size resizes the context
  const ViewOptions& options() const;
  sim::RenderBackend backend() const;

  Image render(const sim::Snapshot& snapshot);
  // The particle panel's point (y, z) at depth x = D/2, and the same point on the void-fraction
  // panel (drawn in the front face, x = 0.99 D), in the last rendered image.
  PixelPoint particle_pixel(double y, double z) const;
  PixelPoint voidage_pixel(double y, double z) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
