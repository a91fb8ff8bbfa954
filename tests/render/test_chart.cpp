// Line charts to PNG (the report's figures): the file is a PNG of the asked size, not blank, and
// each series' colour is drawn; inconsistent series are refused.
#include "render/chart.h"
#include "render/palette.h"
#include "render/scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>

namespace {

namespace fs = std::filesystem;

// The RGBA pixel at p lies within 40 levels (per channel) of a palette colour.
bool is_colour(const std::uint8_t* p, int colour) {
  const render::Rgb c = render::group_colour(colour);
  bool near = true;
  for (int k = 0; k < 3; ++k) near = near && std::abs(p[k] - c[k] * 255.0f) < 40;
  return near;
}

std::size_t pixels_of(const render::Image& im, int colour) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < im.rgba.size(); i += 4) n += is_colour(&im.rgba[i], colour) ? 1 : 0;
  return n;
}

TEST(Chart, DrawsEverySeriesInItsColour) {
  const fs::path png = fs::temp_directory_path() / "fluidbed_chart_test.png";
  render::Chart chart;
  chart.title = "pressure drop against U";
  chart.x_label = "U, m/s";
  chart.y_label = "dP, Pa";
  chart.width = 400;
  chart.height = 300;
  render::Series a{"0 deg", {0, 1, 2, 3, 4}, {0, 2000, 5000, 5900, 5900}, {}, true, true, 0};
  render::Series b{"30 deg", {0, 1, 2, 3, 4}, {0, 1500, 4000, 5100, 5100}, {50, 50, 80, 60, 60}};
  b.colour = 4;
  chart.series = {a, b};
  render::write_chart(chart, png);
  const render::Image im = render::read_png(png);
  EXPECT_EQ(im.width, 400);
  EXPECT_EQ(im.height, 300);
  EXPECT_GT(pixels_of(im, 0), 100u);  // a 2-pixel line across most of the plot
  EXPECT_GT(pixels_of(im, 4), 100u);
  if (std::getenv("FLUIDBED_KEEP_CHART") == nullptr) fs::remove(png);
}

// Arrows of a velocity field: each pair of points one segment, nothing drawn between the pairs.
TEST(Chart, SegmentsJoinOnlyTheirPairs) {
  const fs::path png = fs::temp_directory_path() / "fluidbed_chart_segments.png";
  render::Chart chart;
  chart.width = 400;
  chart.height = 300;
  render::Series arrows;
  arrows.segments = true;
  arrows.colour = 4;
  arrows.x = {0, 1, 3, 4};  // two horizontal strokes with a gap between x = 1 and 3
  arrows.y = {1, 1, 1, 1};
  render::Series frame{"frame", {0, 4}, {0, 2}, {}, true, false, 0};
  chart.series = {frame, arrows};
  render::write_chart(chart, png);
  const render::Image im = render::read_png(png);
  // The row holding most pixels of colour 4, then its runs: two strokes, a gap between them.
  const auto is_arrow = [&](int x, int y) {
    return is_colour(&im.rgba[4 * (static_cast<std::size_t>(y) * im.width + x)], 4);
  };
  int row = 0, best = 0;
  for (int y = 0; y < im.height; ++y) {
    int n = 0;
    for (int x = 0; x < im.width; ++x) n += is_arrow(x, y) ? 1 : 0;
    if (n > best) best = n, row = y;
  }
  ASSERT_GT(best, 60);
  int first = -1, last = -1, widest_gap = 0;
  for (int x = 0; x < im.width; ++x) {
    if (!is_arrow(x, row)) continue;
    if (first < 0) first = x;
    if (last >= 0) widest_gap = std::max(widest_gap, x - last);
    last = x;
  }
  EXPECT_GT(last - first, 200);  // from x = 0 to 4: most of the plot's width
  EXPECT_GT(widest_gap, 40) << "the pairs were joined";
  chart.series[1].x.pop_back();
  chart.series[1].y.pop_back();
  EXPECT_THROW(render::write_chart(chart, png), std::invalid_argument);
  if (std::getenv("FLUIDBED_KEEP_CHART") == nullptr) fs::remove(png);
}

// One angle gives a one-point series: drawn as a marker (VTK cannot draw a line of one point).
TEST(Chart, OnePointIsAMarker) {
  const fs::path png = fs::temp_directory_path() / "fluidbed_chart_one_point.png";
  render::Chart chart;
  chart.width = 300;
  chart.height = 200;
  render::Series one{"one", {10}, {0.8}, {}, false, true, 4};
  chart.series = {one};
  render::write_chart(chart, png);
  EXPECT_GT(pixels_of(render::read_png(png), 4), 4u);
  if (std::getenv("FLUIDBED_KEEP_CHART") == nullptr) fs::remove(png);
}

// A log-log chart over four decades draws both series; a point at 0 on a log axis is refused.
TEST(Chart, LogAxesDrawDecadesAndRefuseZero) {
  const fs::path png = fs::temp_directory_path() / "fluidbed_chart_log.png";
  render::Chart chart;
  chart.width = 400;
  chart.height = 300;
  chart.x_log = chart.y_log = true;
  chart.series = {render::Series{"a", {1, 10, 100}, {1e-4, 1e-3, 1e-2}, {}, true, true, 2},
                  render::Series{"b", {2, 20}, {1e-1, 1e-2}, {}, true, true, 3}};
  render::write_chart(chart, png);
  const render::Image im = render::read_png(png);
  EXPECT_GT(pixels_of(im, 2), 20u);
  EXPECT_GT(pixels_of(im, 3), 20u);
  fs::remove(png);
  chart.series[0].y[0] = 0;
  EXPECT_THROW(render::write_chart(chart, png), std::invalid_argument);
}

TEST(Chart, RefusesSeriesOfDifferentLengths) {
  render::Chart chart;
  chart.series = {render::Series{"bad", {0, 1}, {0}, {}, true, true, 0}};
  EXPECT_THROW(render::write_chart(chart, fs::temp_directory_path() / "never.png"),
               std::invalid_argument);
}

}  // namespace
