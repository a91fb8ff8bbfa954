#include "render/chart.h"

#include "render/font.h"
#include "render/layout.h"
#include "render/offscreen_window.h"
#include "render/palette.h"
#include "render/scene.h"

#include <vtkAxis.h>
#include <vtkCallbackCommand.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

namespace render {

namespace {

vtkSmartPointer<vtkTable> table_of(const std::vector<double>& x, const std::vector<double>& y) {
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> xs, ys;
  xs->SetName("x");
  ys->SetName("y");
  table->AddColumn(xs);
  table->AddColumn(ys);
  table->SetNumberOfRows(static_cast<vtkIdType>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    table->SetValue(static_cast<vtkIdType>(i), 0, x[i]);
    table->SetValue(static_cast<vtkIdType>(i), 1, y[i]);
  }
  return table;
}

void colour_plot(vtkPlot* plot, int colour, float width) {
  const Rgb c = group_colour(colour);
  plot->SetColor(static_cast<unsigned char>(c[0] * 255), static_cast<unsigned char>(c[1] * 255),
                 static_cast<unsigned char>(c[2] * 255), 255);
  plot->SetWidth(width);
}

// The legend in the corner of the plot its entries cover least data in (layout.h), the data
// sampled along their lines in the axes' own (linear or log) coordinates.
void place_legend(const Chart& chart, vtkChartXY* xy) {
  vtkAxis* xa = xy->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* ya = xy->GetAxis(vtkAxis::LEFT);
  const auto to_axis = [](double v, bool log) { return log ? std::log10(std::max(v, 1e-300)) : v; };
  const double x0 = to_axis(xa->GetUnscaledMinimum(), chart.x_log);
  const double x1 = to_axis(xa->GetUnscaledMaximum(), chart.x_log);
  const double y0 = to_axis(ya->GetUnscaledMinimum(), chart.y_log);
  const double y1 = to_axis(ya->GetUnscaledMaximum(), chart.y_log);
  std::vector<std::array<double, 2>> points;
  std::size_t entries = 0, longest = 0;
  const auto add = [&](double x, double y) {
    if (x1 > x0 && y1 > y0)
      points.push_back(
          {(to_axis(x, chart.x_log) - x0) / (x1 - x0), (to_axis(y, chart.y_log) - y0) / (y1 - y0)});
  };
  for (const Series& s : chart.series) {
    if (!s.label.empty() && !s.x.empty()) {
      ++entries;
      longest = std::max(longest, s.label.size());
    }
    const bool joined = s.line || s.segments;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      add(s.x[i], s.y[i]);
      if (!s.y_error.empty()) {
        add(s.x[i], s.y[i] - s.y_error[i]);
        add(s.x[i], s.y[i] + s.y_error[i]);
      }
      const bool next = joined && i + 1 < s.x.size() && !(s.segments && i % 2 == 1);
      for (int k = 1; next && k < 16; ++k) {  // along the line to the next point
        const double f = k / 16.0;
        add(s.x[i] + f * (s.x[i + 1] - s.x[i]), s.y[i] + f * (s.y[i + 1] - s.y[i]));
      }
    }
  }
  // The legend's box at these font sizes (14 px labels): about 8 px a character plus the symbol,
  // 21 px a line; the plot area is the chart less about 90 x 80 px of axes and title.
  const double plot_w = std::max(100, chart.width - 90), plot_h = std::max(100, chart.height - 80);
  const double w = (8.0 * static_cast<double>(longest) + 50) / plot_w;
  const double h = (21.0 * static_cast<double>(entries) + 12) / plot_h;
  // Rising data leave the bottom right or the top left; falling (work-precision) the top right.
  const std::vector<Corner> preference =
      chart.y_log ? std::vector<Corner>{Corner::top_right, Corner::bottom_left, Corner::top_left,
                                        Corner::bottom_right}
                  : std::vector<Corner>{Corner::bottom_right, Corner::top_left, Corner::top_right,
                                        Corner::bottom_left};
  const Corner c = emptiest_corner(points, w, h, preference);
  const bool right = c == Corner::bottom_right || c == Corner::top_right;
  const bool top = c == Corner::top_right || c == Corner::top_left;
  xy->GetLegend()->SetHorizontalAlignment(right ? vtkChartLegend::RIGHT : vtkChartLegend::LEFT);
  xy->GetLegend()->SetVerticalAlignment(top ? vtkChartLegend::TOP : vtkChartLegend::BOTTOM);
}

}  // namespace

void write_chart(const Chart& chart, const std::filesystem::path& png, sim::RenderBackend backend) {
  HeadlessContext context(backend, chart.width, chart.height);
  detail::OffscreenWindow offscreen;
  vtkGenericOpenGLRenderWindow* window = offscreen.window;
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  window->AddRenderer(renderer);
  offscreen.attach(context, chart.width, chart.height);

  vtkNew<vtkChartXY> xy;
  vtkNew<vtkContextScene> scene;
  vtkNew<vtkContextActor> actor;
  scene->AddItem(xy);
  actor->SetScene(scene);
  renderer->AddActor(actor);
  scene->SetRenderer(renderer);

  xy->SetTitle(chart.title);
  xy->GetTitleProperties()->SetFontSize(18);
  apply_font(xy->GetTitleProperties());
  xy->GetAxis(vtkAxis::BOTTOM)->SetTitle(chart.x_label);
  xy->GetAxis(vtkAxis::LEFT)->SetTitle(chart.y_label);
  for (int a : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
    xy->GetAxis(a)->GetTitleProperties()->SetFontSize(16);
    xy->GetAxis(a)->GetLabelProperties()->SetFontSize(14);
    apply_font(xy->GetAxis(a)->GetTitleProperties());
    apply_font(xy->GetAxis(a)->GetLabelProperties());
  }
  xy->SetShowLegend(true);
  xy->GetLegend()->GetLabelProperties()->SetFontSize(14);
  apply_font(xy->GetLegend()->GetLabelProperties());

  double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
  std::vector<vtkSmartPointer<vtkTable>> tables;  // alive while the chart draws
  for (const Series& s : chart.series) {
    if (s.x.size() != s.y.size() || (!s.y_error.empty() && s.y_error.size() != s.y.size()))
      throw std::invalid_argument("chart '" + chart.title + "', series '" + s.label +
                                  "': x, y (and y_error) must have the same length");
    if (s.x.empty()) continue;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const bool bad_x = chart.x_log && !(s.x[i] > 0), bad_y = chart.y_log && !(s.y[i] > 0);
      if (bad_x || bad_y)
        throw std::invalid_argument("chart '" + chart.title + "', series '" + s.label +
                                    "': a value <= 0 on a logarithmic axis");
      const double e = s.y_error.empty() ? 0.0 : s.y_error[i];
      x_lo = std::min(x_lo, s.x[i]);
      x_hi = std::max(x_hi, s.x[i]);
      y_lo = std::min(y_lo, s.y[i] - e);
      y_hi = std::max(y_hi, s.y[i] + e);
    }
    tables.push_back(table_of(s.x, s.y));
    if (s.segments) {
      if (s.x.size() % 2 != 0)
        throw std::invalid_argument("chart '" + chart.title + "', series '" + s.label +
                                    "': segments need an even number of points");
      auto* segments = vtkPlotLine::SafeDownCast(xy->AddPlot(vtkChart::LINE));
      segments->SetInputData(tables.back(), 0, 1);
      segments->SetPolyLine(false);
      segments->SetMarkerStyle(vtkPlotPoints::NONE);
      segments->SetLabel(s.label);
      segments->SetLegendVisibility(!s.label.empty());
      colour_plot(segments, s.colour, s.width > 0 ? s.width : 1.5f);
      continue;
    }
    const bool joined = s.line && s.x.size() >= 2;  // VTK refuses a line of one point
    if (joined) {
      vtkPlot* line = xy->AddPlot(vtkChart::LINE);
      line->SetInputData(tables.back(), 0, 1);
      line->SetLabel(s.label);
      colour_plot(line, s.colour, s.width > 0 ? s.width : 2.0f);
      static_cast<vtkPlotPoints*>(line)->SetMarkerStyle(s.points ? vtkPlotPoints::CIRCLE
                                                                 : vtkPlotPoints::NONE);
    }
    if ((s.points || s.line) && !joined) {
      vtkPlot* points = xy->AddPlot(vtkChart::POINTS);
      points->SetInputData(tables.back(), 0, 1);
      points->SetLabel(s.label);
      colour_plot(points, s.colour, 2.0f);
    }
    if (!s.y_error.empty()) {  // vertical segments: pairs of points, drawn as separate lines
      std::vector<double> ex, ey;
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        ex.insert(ex.end(), {s.x[i], s.x[i]});
        ey.insert(ey.end(), {s.y[i] - s.y_error[i], s.y[i] + s.y_error[i]});
      }
      tables.push_back(table_of(ex, ey));
      auto* bars = vtkPlotLine::SafeDownCast(xy->AddPlot(vtkChart::LINE));
      bars->SetInputData(tables.back(), 0, 1);
      bars->SetPolyLine(false);
      bars->SetMarkerStyle(vtkPlotPoints::NONE);
      bars->SetLegendVisibility(false);
      colour_plot(bars, s.colour, 1.5f);
    }
  }
  if (x_lo <= x_hi && (chart.x_log || chart.y_log)) {
    // Log axes: a factor of margin each way, the range in data units (VTK takes the log itself).
    const auto log_range = [](vtkAxis* axis, double lo, double hi) {
      axis->SetLogScale(true);
      axis->SetBehavior(vtkAxis::FIXED);
      axis->SetUnscaledRange(lo / 1.3, hi * 1.3);
    };
    const auto linear_range = [](vtkAxis* axis, double lo, double hi) {
      const double m = 0.05 * std::max(hi - lo, 1e-12);
      axis->SetBehavior(vtkAxis::FIXED);
      axis->SetRange(lo - m, hi + m);
    };
    (chart.x_log ? log_range : linear_range)(xy->GetAxis(vtkAxis::BOTTOM), x_lo, x_hi);
    if (chart.y_log) y_lo = std::max(y_lo, 1e-300);
    (chart.y_log ? log_range : linear_range)(xy->GetAxis(vtkAxis::LEFT), y_lo, y_hi);
  } else if (x_lo <= x_hi) {
    if (chart.x_from_zero) x_lo = std::min(0.0, x_lo);
    if (chart.y_from_zero) y_lo = std::min(0.0, y_lo);
    const double xm = 0.03 * std::max(x_hi - x_lo, 1e-12), ym = 0.05 * std::max(y_hi - y_lo, 1e-12);
    xy->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
    xy->GetAxis(vtkAxis::BOTTOM)->SetRange(x_lo - (chart.x_from_zero ? 0 : xm), x_hi + xm);
    xy->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
    xy->GetAxis(vtkAxis::LEFT)->SetRange(y_lo - (chart.y_from_zero ? 0 : ym), y_hi + ym);
  }
  place_legend(chart, xy);
  window->Render();

  const Image image = offscreen.read(chart.width, chart.height);
  write_png(image, png, 4);
  context.make_current();
  window->Finalize();
}

}  // namespace render
