#include "app/ui/charts.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace app {

std::vector<float> nice_ticks(float lo, float hi, int most) {
  std::vector<float> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || most < 2) return ticks;
  const double raw = (hi - lo) / (most - 1);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = decade;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= raw) {
      step = m * decade;
      break;
    }
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(static_cast<float>(std::abs(t) < 1e-9 * step ? 0.0 : t));
  return ticks;
}

namespace {

std::string tick_text(float v, float step) {
  char text[32];
  const int decimals = step >= 1 ? 0 : std::min(4, static_cast<int>(std::ceil(-std::log10(step))));
  std::snprintf(text, sizeof text, "%.*f", decimals, static_cast<double>(v));
  return text;
}

void data_range(const Chart& c, bool x, float& lo, float& hi) {
  lo = 1e30f;
  hi = -1e30f;
  for (const ChartSeries& s : c.series) {
    const std::vector<float>& v = x ? s.x : s.y;
    const std::vector<float>& other = x ? s.y : s.x;
    for (std::size_t i = 0; i < v.size() && i < other.size(); ++i)
      if (std::isfinite(v[i]) && std::isfinite(other[i])) {
        lo = std::min(lo, v[i]);
        hi = std::max(hi, v[i]);
      }
  }
  for (const ChartMark& m : c.marks)
    if (m.vertical == x && std::isfinite(m.value)) {
      lo = std::min(lo, m.value);
      hi = std::max(hi, m.value);
    }
  if (!x && c.y_from_zero) lo = std::min(lo, 0.0f);
  if (lo > hi) return;
  if (hi - lo < 1e-6f * std::max(1.0f, std::abs(hi))) {  // one value: a band around it
    const float pad = std::max(1e-3f, 0.1f * std::abs(hi));
    lo -= pad;
    hi += pad;
  } else if (!x) {
    const float pad = 0.05f * (hi - lo);
    hi += pad;
    if (!c.y_from_zero) lo -= pad;
  }
}

}  // namespace

bool draw_chart(const Chart& c) {
  bool any = false;
  for (const ChartSeries& s : c.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      any = any || (std::isfinite(s.x[i]) && std::isfinite(s.y[i]));
  if (!any) {
    ImGui::TextDisabled("%s: no data yet", c.title.c_str());
    return false;
  }
  float x_lo = c.x_lo, x_hi = c.x_hi, y_lo = c.y_lo, y_hi = c.y_hi;
  if (!(x_hi > x_lo)) data_range(c, true, x_lo, x_hi);
  if (!(y_hi > y_lo)) data_range(c, false, y_lo, y_hi);

  ImGui::TextUnformatted(c.title.c_str());
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float font = ImGui::GetFontSize();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = ImGui::GetContentRegionAvail().x;
  const float left = origin.x + 5.5f * font * 0.6f + 8;  // room for the y tick values
  const float right = origin.x + width - 4;
  const float top = origin.y + 2;
  const float bottom = top + c.height;
  const auto px = [&](float x) { return left + (x - x_lo) / (x_hi - x_lo) * (right - left); };
  const auto py = [&](float y) { return bottom - (y - y_lo) / (y_hi - y_lo) * (bottom - top); };
  const ImU32 axis = IM_COL32(90, 90, 90, 255), grid = IM_COL32(210, 210, 210, 255),
              text = IM_COL32(40, 40, 40, 255);
  draw->AddRectFilled(ImVec2(left, top), ImVec2(right, bottom), IM_COL32(255, 255, 255, 255));
  // Ticks, grid lines and their values.
  const std::vector<float> yt = nice_ticks(y_lo, y_hi, 4), xt = nice_ticks(x_lo, x_hi, 5);
  const float ystep = yt.size() > 1 ? yt[1] - yt[0] : y_hi - y_lo;
  const float xstep = xt.size() > 1 ? xt[1] - xt[0] : x_hi - x_lo;
  for (float v : yt) {
    const float y = py(v);
    draw->AddLine(ImVec2(left, y), ImVec2(right, y), grid);
    const std::string t = tick_text(v, ystep);
    const ImVec2 size = ImGui::CalcTextSize(t.c_str());
    draw->AddText(ImVec2(left - size.x - 4, y - size.y / 2), text, t.c_str());
  }
  for (float v : xt) {
    const float x = px(v);
    draw->AddLine(ImVec2(x, top), ImVec2(x, bottom), grid);
    const std::string t = tick_text(v, xstep);
    const ImVec2 size = ImGui::CalcTextSize(t.c_str());
    // Centred under its tick, kept inside the frame's width (the last one would be cut off).
    draw->AddText(ImVec2(std::clamp(x - size.x / 2, origin.x, right - size.x), bottom + 2), text,
                  t.c_str());
  }
  draw->AddRect(ImVec2(left, top), ImVec2(right, bottom), axis);
  draw->PushClipRect(ImVec2(left, top), ImVec2(right, bottom), true);
  for (const ChartMark& m : c.marks) {
    if (!std::isfinite(m.value)) continue;
    const ImU32 colour = m.colour;
    if (m.vertical) {
      const float x = px(m.value);
      draw->AddLine(ImVec2(x, top), ImVec2(x, bottom), colour, 1.5f);
      draw->AddText(ImVec2(x + 3, bottom - font - 2), colour, m.label.c_str());  // low right
    } else {
      const float y = py(m.value);
      draw->AddLine(ImVec2(left, y), ImVec2(right, y), colour, 1.5f);
      const float w = ImGui::CalcTextSize(m.label.c_str()).x;  // right end, under the line
      draw->AddText(ImVec2(right - w - 3, std::min(y + 2, bottom - font - 1)), colour,
                    m.label.c_str());
    }
  }
  for (const ChartSeries& s : c.series) {
    bool have_last = false;
    ImVec2 last;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        have_last = false;
        continue;
      }
      const ImVec2 p(px(s.x[i]), py(s.y[i]));
      if (s.points)
        draw->AddCircleFilled(p, 2.5f, s.colour);
      else if (have_last)
        draw->AddLine(last, p, s.colour, 1.5f);
      last = p;
      have_last = true;
    }
  }
  draw->PopClipRect();
  // Axis labels: y above its tick values, x under the tick values.
  const ImVec2 xs = ImGui::CalcTextSize(c.x_axis.c_str());
  draw->AddText(ImVec2(right - xs.x, bottom + font + 3), text, c.x_axis.c_str());
  draw->AddText(ImVec2(origin.x, bottom + font + 3), text, c.y_axis.c_str());
  ImGui::Dummy(ImVec2(width, c.height + 2 * font + 8));
  return true;
}

}  // namespace app
