#include "app/ui/panels.h"

#include "sim/angles.h"
#include "sim/fidelity.h"
#include "sim/parameters.h"
#include "sim/snapshot.h"

#include "app/ui/charts.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace app {

sim::Case ui_run_case(const sim::Case& setup, unsigned hardware_threads) {
  // The view renderer and the UI need a core: with numerics.threads = 0 (all cores) the
  // simulation's OpenMP threads would spin against them (measured: a 500-particle bed ran at
  // 0.1 simulated s per wall s with 2 OpenMP threads on 2 cores, 0.45 with 1).
  sim::Case c = setup;
  if (c.numerics.threads == 0)
    c.numerics.threads = std::max(1, static_cast<int>(hardware_threads) - 1);
  return c;
}

float max_inlet_velocity(const sim::Case& setup) {
  // The slider stops at the gas convection's CFL limit, at the velocity that presses a bed held
  // on the lid harder than `check` accepts (sim::kLidOverlapLimit) and, on Hertz-Mindlin, where
  // the stiffer contacts of a faster gas take the step past its stability limit.
  double most = 6.0;
  for (const double limit : {setup.derived.gas_velocity_limit, setup.derived.lid_velocity_limit,
                             sim::stable_inlet_velocity(setup)})
    if (limit > 0) most = std::min(most, limit);
  return static_cast<float>(most);
}

double upright_bed_weight(const sim::Case& setup) {
  const double area = setup.column.width * setup.column.depth;
  return static_cast<double>(setup.particles.count) * setup.derived.particle_volume *
         (setup.particles.density - setup.gas.density) * sim::kGravity / area;
}

double bed_weight_mark(const UiState& st) {
  return st.bed_weight * std::cos(sim::radians(st.angle_deg));
}

double umf_tick_fraction(const UiState& st) {
  return st.max_inlet_velocity > 0 ? std::clamp(st.umf / st.max_inlet_velocity, 0.0, 1.0) : 0.0;
}

UiState initial_ui_state(const sim::Case& setup, unsigned hardware_threads) {
  UiState st;
  st.angle_deg = static_cast<float>(setup.column.angle_deg);
  st.inlet_velocity = static_cast<float>(
      setup.inlet.schedule.empty() ? setup.inlet.velocity : setup.inlet.schedule.front().u);
  st.umf = setup.derived.umf_ergun;
  st.bed_weight = upright_bed_weight(setup);
  st.max_inlet_velocity = max_inlet_velocity(setup);
  st.gas = setup.gas.model == sim::GasModel::coupled;
  st.fidelity = fidelity_line(setup);
  st.run_case = ui_run_case(setup, hardware_threads);
  if (setup.gas.model == sim::GasModel::coupled && setup.gas.cells_x > 1) {
    st.slices = setup.gas.cells_x;
    st.slice = slice_at(st, setup.output.slice_x);
  }
  return st;
}

int slice_at(const UiState& st, double x) {
  if (st.slices <= 0) return -1;
  return sim::slice_through(x, st.run_case.column.depth / st.slices, st.slices);  // as the grid's
}

Command view_slice_command(const UiState& st, int slice) {
  Command c;
  c.kind = Command::Kind::set_view_slice;
  c.value = slice < 0 ? -1.0 : (slice + 0.5) * st.run_case.column.depth / std::max(st.slices, 1);
  return c;
}

sim::Case preset_case(const sim::Case& running, const BedPreset& preset) {
  sim::Case next = running;
  next.particles.count = preset.count;
  next.particles.diameter = preset.diameter;
  sim::derive(next);  // mass, contact time, dt, u_mf, expected bed height of these particles
  return next;
}

void follow_runner(UiState& st, const RunnerStatus& status) {
  // While the bed is being made the status still shows the old bed's controls; after this, the
  // sliders are the user's again (a status lagging behind a drag must not pull them back).
  if (status.resets == st.resets_followed) return;
  if (status.phase != Phase::running && status.phase != Phase::paused) return;
  st.angle_deg = static_cast<float>(status.angle_deg);
  st.inlet_velocity = static_cast<float>(status.inlet_velocity);
  if (st.slices > 0) st.slice = status.view_slice;
  st.resets_followed = status.resets;
}

const std::vector<BedPreset>& bed_presets() {
  static const std::vector<BedPreset> presets = {
      {"2,000 x 4 mm (demo, fast)", 2000, 4e-3},
      {"5,000 x 4 mm (demo)", 5000, 4e-3},
      {"20,000 x 4 mm (the paper)", 20000, 4e-3},
      {"8,000 x 3 mm", 8000, 3e-3},
  };
  return presets;
}

void LivePlots::add(double t, double dp, double height, double lacey, double degree_of_mixing) {
  time.push_back(static_cast<float>(t));
  pressure_drop.push_back(static_cast<float>(dp));
  bed_height.push_back(static_cast<float>(height));
  mixing.push_back(static_cast<float>(lacey));
  dm.push_back(static_cast<float>(degree_of_mixing));
  while (!time.empty() && time.back() - time.front() > window) {
    time.pop_front();
    pressure_drop.pop_front();
    bed_height.pop_front();
    mixing.pop_front();
    dm.pop_front();
  }
}

void LivePlots::clear() {
  time.clear();
  pressure_drop.clear();
  bed_height.clear();
  mixing.clear();
  dm.clear();
}

void DpCurve::add(double u, double dp) {
  if (!std::isfinite(u) || !std::isfinite(dp) || u < 0 || u > 1000) return;
  const auto k = static_cast<std::size_t>(u / bin);
  if (k >= sum.size()) {
    sum.resize(k + 1, 0.0);
    count.resize(k + 1, 0);
  }
  sum[k] += dp;
  ++count[k];
}

void DpCurve::clear() {
  sum.clear();
  count.clear();
}

void DpCurve::points(std::vector<float>& u, std::vector<float>& dp) const {
  u.clear();
  dp.clear();
  for (std::size_t k = 0; k < sum.size(); ++k)
    if (count[k] > 0) {
      u.push_back(static_cast<float>((static_cast<double>(k) + 0.5) * bin));
      dp.push_back(static_cast<float>(sum[k] / count[k]));
    }
}

std::string fidelity_line(const sim::Case& setup) {
  const sim::Derived& d = setup.derived;
  char text[200];
  const char* realised = "";
  if (setup.time.fidelity == sim::Fidelity::paper)
    realised = "; realised e 0.80-1.03 for 0.9 (measured)";
  else if (d.steps_per_contact >= 19.5)
    realised = "; realised e within 0.01";
  const std::string name(sim::fidelity_preset(setup.time.fidelity).name);
  std::snprintf(text, sizeof text, "%s: dt %.2g s = t_c/%.1f, gas every %d%s", name.c_str(), d.dt,
                d.steps_per_contact, d.gas_every, realised);
  return text;
}

namespace {

Command command(Command::Kind kind) {
  Command c;
  c.kind = kind;
  return c;
}

WidgetRect last_item(bool slider) {
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  return {lo.x, lo.y, slider ? ImGui::CalcItemWidth() : hi.x - lo.x, hi.y - lo.y};
}

// A live plot against the run time, with axes and units; the newest value in the title.
void time_plot(const char* title, const std::deque<float>& time, const std::deque<float>& values,
               const char* axis, const char* unit) {
  Chart c;
  char text[96];
  std::snprintf(text, sizeof text, "%s: %.4g %s", title, values.empty() ? 0.0 : values.back(),
                unit);
  c.title = text;
  c.x_axis = "run time, s";
  c.y_axis = axis;
  c.height = 55;
  c.series.push_back({std::vector<float>(time.begin(), time.end()),
                      std::vector<float>(values.begin(), values.end())});
  draw_chart(c);
}

// --- The panels, one function each (draw_panels() calls them in this order) ---

// Run control: pause, step, reset, quit, record, snapshot.
void run_panel(UiState& st, const RunnerStatus& status, PanelResult& out) {
  if (!ImGui::CollapsingHeader("Run", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const bool paused = status.phase == Phase::paused;
  if (ImGui::Button(paused ? "Resume" : "Pause")) {
    out.commands.push_back(command(paused ? Command::Kind::resume : Command::Kind::pause));
  }
  out.pause = last_item(false);
  ImGui::SameLine();
  if (ImGui::Button("Step")) out.commands.push_back(command(Command::Kind::step_once));
  ImGui::SameLine();
  if (ImGui::Button("Reset")) out.commands.push_back(command(Command::Kind::reset));
  out.reset = last_item(false);
  ImGui::SameLine();
  if (ImGui::Button("Quit")) out.quit = true;
  if (!status.recording) {
    if (ImGui::Button("Record")) {
      Command c = command(Command::Kind::start_recording);
      c.path = st.record_dir;
      out.commands.push_back(c);
    }
  } else if (ImGui::Button("Stop recording")) {
    out.commands.push_back(command(Command::Kind::stop_recording));
  }
  ImGui::SameLine();
  if (ImGui::Button("Save snapshot")) {
    Command c = command(Command::Kind::save_snapshot);
    c.path = st.snapshot_path;
    out.commands.push_back(c);
  }
  if (status.recording)
    ImGui::Text("recording to %s: %zu frames", status.recording_dir.c_str(),
                status.frames_recorded);
  if (status.recordings_finishing > 0)
    ImGui::Text("writing the movie of %zu stopped recording%s", status.recordings_finishing,
                status.recordings_finishing == 1 ? "" : "s");
}

// Physics: the angle and U sliders (u_mf marked under U), the bed presets.
void physics_panel(UiState& st, float panel_width, PanelResult& out) {
  if (!ImGui::CollapsingHeader("Physics", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::PushItemWidth(panel_width * 0.55f);
  if (ImGui::SliderFloat("angle, deg", &st.angle_deg, static_cast<float>(sim::kAngleRange.lo),
                         static_cast<float>(sim::kAngleRange.hi), "%.1f")) {
    Command c = command(Command::Kind::set_angle);
    c.value = st.angle_deg;
    out.commands.push_back(c);
  }
  out.angle = last_item(true);
  if (st.gas) {
    if (ImGui::SliderFloat("U, m/s", &st.inlet_velocity, 0.0f, st.max_inlet_velocity, "%.2f")) {
      Command c = command(Command::Kind::set_inlet_velocity);
      c.value = st.inlet_velocity;
      out.commands.push_back(c);
    }
    out.inlet_velocity = last_item(true);
    // u_mf marked under the slider: a tick at its position along the frame.
    const ImVec2 lo = ImGui::GetItemRectMin();
    const float frame = ImGui::CalcItemWidth();
    const float x = lo.x + frame * static_cast<float>(umf_tick_fraction(st));
    const float y = ImGui::GetItemRectMax().y;
    ImGui::GetWindowDrawList()->AddTriangleFilled(ImVec2(x, y - 6), ImVec2(x - 4, y + 2),
                                                  ImVec2(x + 4, y + 2), IM_COL32(230, 80, 40, 255));
    ImGui::Text("u_mf (Ergun, eps 0.45) = %.2f m/s%s", st.umf,
                st.inlet_velocity > st.umf ? ": fluidized" : ": fixed bed");
  } else {
    ImGui::TextDisabled("no gas in this case (gas.model = \"none\")");
  }
  const auto& presets = bed_presets();
  const char* current = st.preset < 0 ? "the case's bed" : presets[st.preset].name.c_str();
  const bool open = ImGui::BeginCombo("bed", current);
  if (!open) out.bed = last_item(true);  // (open, the last item is the list's window)
  if (open) {
    for (int i = 0; i < static_cast<int>(presets.size()); ++i) {
      const bool picked = ImGui::Selectable(presets[i].name.c_str(), i == st.preset);
      out.bed_items.push_back(last_item(false));
      if (picked) {
        st.preset = i;
        Command c = command(Command::Kind::reset);
        c.reset_case = preset_case(st.run_case, presets[i]);
        st.umf = c.reset_case->derived.umf_ergun;
        st.bed_weight = c.reset_case->derived.bed_weight_per_area;
        st.dp_curve.clear();
        st.max_inlet_velocity = max_inlet_velocity(*c.reset_case);
        st.fidelity = fidelity_line(*c.reset_case);
        out.commands.push_back(c);
        st.plots.clear();
      }
    }
    ImGui::EndCombo();
  }
  ImGui::PopItemWidth();
}

// A 3-D gas: the void map (and the bubble count) shows the depth average or one slice of cells.
void slice_control(UiState& st, PanelResult& out) {
  if (st.slices <= 0) return;
  bool mean = st.slice < 0;
  int slice = st.slice;
  if (ImGui::Checkbox("depth average", &mean)) slice = mean ? -1 : st.slices / 2;
  out.slice_mean = last_item(false);
  if (!mean) {
    const double h = st.run_case.column.depth / st.slices * 1000;  // mm
    int shown = slice + 1;
    const std::string label = "of " + std::to_string(st.slices) + ": x " +
                              std::to_string(static_cast<int>(std::lround(slice * h))) + "-" +
                              std::to_string(static_cast<int>(std::lround((slice + 1) * h))) +
                              " mm";
    if (ImGui::SliderInt("slice", &shown, 1, st.slices, ("%d " + label).c_str()))
      slice = std::clamp(shown, 1, st.slices) - 1;
    out.slice = last_item(true);
  }
  if (slice != st.slice) {
    st.slice = slice;
    out.commands.push_back(view_slice_command(st, slice));
  }
}

// View: colouring, the void map (a 3-D gas: its slice), outlines, 3-D camera, zoom.
void view_panel(UiState& st, PanelResult& out) {
  if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
  int colour = static_cast<int>(st.view.colour_by);
  ImGui::RadioButton("group", &colour, 0);
  ImGui::SameLine();
  ImGui::RadioButton("speed", &colour, 1);
  ImGui::SameLine();
  ImGui::RadioButton("vertical v", &colour, 2);
  st.view.colour_by = static_cast<sim::ColourMode>(colour);
  ImGui::Checkbox("void fraction map", &st.view.voidage_map);
  ImGui::SameLine();
  bool outlines = st.view.bubble_eps > 0;
  if (ImGui::Checkbox("bubbles", &outlines)) st.view.bubble_eps = outlines ? 0.8 : 0.0;
  slice_control(st, out);
  ImGui::Checkbox("3-D", &st.view.three_d);
  ImGui::SameLine();
  bool lab = st.view.frame == sim::ViewMode::lab;
  if (ImGui::Checkbox("lab frame", &lab))
    st.view.frame = lab ? sim::ViewMode::lab : sim::ViewMode::column;
  if (st.view.three_d) {
    float az = static_cast<float>(st.view.azimuth_deg);
    float el = static_cast<float>(st.view.elevation_deg);
    if (ImGui::SliderFloat("azimuth", &az, -180.0f, 180.0f, "%.0f")) st.view.azimuth_deg = az;
    if (ImGui::SliderFloat("elevation", &el, -80.0f, 80.0f, "%.0f")) st.view.elevation_deg = el;
  }
  float zoom = static_cast<float>(st.view.zoom);
  if (ImGui::SliderFloat("zoom", &zoom, 0.5f, 4.0f, "%.2f")) st.view.zoom = zoom;
}

// Live plots: dP against U with u_mf and the weight marked, and the time plots.
void plots_panel(UiState& st) {
  if (!ImGui::CollapsingHeader("Plots", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (st.gas) {
    Chart c;
    c.title = "dP against U (mean per 0.05 m/s, whole run)";
    c.x_axis = "U, m/s";
    c.y_axis = "dP, Pa";
    c.height = 80;
    c.x_lo = 0;
    c.x_hi = st.max_inlet_velocity;
    c.y_from_zero = true;
    ChartSeries curve;
    curve.points = true;
    st.dp_curve.points(curve.x, curve.y);
    c.series.push_back(std::move(curve));
    c.marks.push_back({true, static_cast<float>(st.umf), "u_mf (Ergun)"});
    if (st.bed_weight > 0)
      c.marks.push_back(
          {false, static_cast<float>(bed_weight_mark(st)), "bed weight / area", 0xFF40A040});
    draw_chart(c);
    if (st.bubbles >= 0) ImGui::Text("bubbles now: %d  (%s)", st.bubbles, st.regime.c_str());
  }
  time_plot("dP", st.plots.time, st.plots.pressure_drop, "dP, Pa", "Pa");
  time_plot("bed height", st.plots.time, st.plots.bed_height, "height, m", "m");
  time_plot("DM (paper Eq. 15)", st.plots.time, st.plots.dm, "DM, -", "");
  time_plot("mixing (Lacey)", st.plots.time, st.plots.mixing, "Lacey, -", "");
}

// The status line along the bottom of the display.
void status_line(const UiState& st, const RunnerStatus& status, float status_height) {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - status_height));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, status_height));
  ImGui::Begin(
      "status", nullptr,
      ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  ImGui::Text(
      "%s | t %.3f s | sim/wall %.3f | %.2g particle-steps/s | UI %.0f fps | view %.0f "
      "fps | %zu particles | %s%s%s",
      std::string(name_of(status.phase)).c_str(), status.run_time, status.sim_speed,
      status.particle_steps_per_second, st.ui_fps, st.view_fps, status.particles,
      st.fidelity.c_str(), status.error.empty() ? "" : " | ERROR: ", status.error.c_str());
  ImGui::End();
}

}  // namespace

PanelResult draw_panels(UiState& st, const RunnerStatus& status, const UiLayout& layout) {
  const float panel_width = layout.panel_width, status_height = layout.status_height;
  follow_runner(st, status);
  PanelResult out;
  const render::ViewOptions before = st.view;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - panel_width, 0));
  ImGui::SetNextWindowSize(ImVec2(panel_width, io.DisplaySize.y - status_height));
  ImGui::Begin("FluidBed", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  run_panel(st, status, out);
  physics_panel(st, panel_width, out);
  view_panel(st, out);
  plots_panel(st);
  ImGui::End();
  status_line(st, status, status_height);

  const render::ViewOptions& a = before;
  const render::ViewOptions& b = st.view;
  out.view_changed = a.colour_by != b.colour_by || a.voidage_map != b.voidage_map ||
                     a.bubble_eps != b.bubble_eps || a.three_d != b.three_d || a.frame != b.frame ||
                     a.azimuth_deg != b.azimuth_deg || a.elevation_deg != b.elevation_deg ||
                     a.zoom != b.zoom;
  return out;
}

}  // namespace app
