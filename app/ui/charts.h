// Charts of the UI's live plots, drawn with ImGui's draw list: a frame with axes, tick values and
// units on both axes, one or more point series, and optional marker lines (u_mf, the bed weight).
// GL-free like the panels (tested with synthetic input, no renderer).
#pragma once

#include <string>
#include <vector>

namespace app {

struct ChartSeries {
  std::vector<float> x, y;       // same length; non-finite points are skipped
  unsigned colour = 0xFF2060C0;  // ImGui IM_COL32 (ABGR)
  bool points = false;           // markers instead of a line
};

struct ChartMark {
  bool vertical = true;  // a line at x = value (else at y = value)
  float value = 0;
  std::string label;  // drawn beside the line
  unsigned colour = 0xFF2850E6;
};

struct Chart {
  std::string title;   // above the frame, e.g. "dP against U"
  std::string x_axis;  // label with unit, e.g. "U, m/s"
  std::string y_axis;  // e.g. "dP, Pa"
  float height = 90;   // of the plotting frame, px
  // Axis ranges; lo >= hi means "from the data" (with the marks included).
  float x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
  bool y_from_zero = false;  // a data-chosen y range starts at 0
  std::vector<ChartSeries> series;
  std::vector<ChartMark> marks;
};

// "Nice" tick values covering [lo, hi] (1, 2 or 5 x 10^k apart, at most `most` of them).
std::vector<float> nice_ticks(float lo, float hi, int most = 5);

// Draws the chart at the cursor, the full width of the window's content region, and advances the
// cursor below it. Returns false (and draws a "no data yet" line) when no series has a point.
bool draw_chart(const Chart& chart);

}  // namespace app
