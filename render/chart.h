// Line charts to PNG (VTK's vtkChartXY, offscreen): the figures of the reproduction report.
// VTK-free header; the chart is drawn in a headless context of its own on the calling thread.
#pragma once

#include "render/headless_context.h"

#include <filesystem>
#include <string>
#include <vector>

namespace render {

struct Series {
  std::string label;
  std::vector<double> x, y;
  std::vector<double> y_error;  // optional, same length as y: drawn as error bars
  bool points = true;           // markers at the data
  bool line = true;             // lines between them
  int colour = 0;               // index into the group palette (palette.h)
  bool segments = false;        // x, y hold point pairs: disjoint segments (arrows), no markers
  float width = 0;              // line width, pixels; 0: 2 (lines), 1.5 (segments, error bars)
};

struct Chart {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  int width = 900, height = 600;  // pixels
  bool x_from_zero = false, y_from_zero = false;
  // Logarithmic axes (values must be > 0 there; a non-positive value is refused by write_chart).
  bool x_log = false, y_log = false;
};

// Draws the chart and writes it as a PNG (temporary name + rename). Throws std::runtime_error
// naming the path on a write error.
void write_chart(const Chart& chart, const std::filesystem::path& png,
                 sim::RenderBackend backend = sim::RenderBackend::osmesa);

}  // namespace render
