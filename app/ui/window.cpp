#include "app/ui/window.h"

#include "sim/analysis.h"
#include "sim/analysis/bubbles.h"
#include "sim/analysis/mixing.h"
#include "sim/clock.h"
#include "sim/step.h"

#include "app/ui/panels.h"
#include "app/ui/platform.h"
#include "app/ui/runner.h"
#include "app/ui/script.h"
#include "app/ui/view_renderer.h"

#include <imgui.h>

#include <algorithm>
#include <backends/imgui_impl_opengl3.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace app {

namespace {

using sim::Clock;
// UI frames per second, at most: above 30 (smooth controls) and no more, since on 2 cores every
// UI frame drawn by the software renderer is time the simulation does not get.
constexpr double kMaxUiFps = 34;

// What a script or lesson action asks of the frame besides a runner command.
struct ActionEffect {
  bool command = false;  // `c` goes to the runner
  Command c;
  std::string screenshot;  // a PNG to write after this frame is drawn
  bool quit = false;
};

// One script or lesson action at run time `run_time`, through the same command path as the panels;
// the sliders in `st` follow what it sets.
ActionEffect take_action(const Action& a, double run_time, UiState& st) {
  ActionEffect e;
  e.command = true;
  Command& c = e.c;
  if (a.name == "angle") {
    c.kind = Command::Kind::set_angle;
    c.value = std::stod(a.value);
    st.angle_deg = static_cast<float>(c.value);
  } else if (a.name == "u") {
    st.inlet_follows_runner = false;
    c.kind = Command::Kind::set_inlet_velocity;
    c.value = std::stod(a.value);
    st.inlet_velocity = static_cast<float>(c.value);
  } else if (a.name == "ramp") {  // U0,U1,T: U(t) in the simulation, from now (or @T)
    double u0 = 0, u1 = 0, duration = 0;
    std::sscanf(a.value.c_str(), "%lf,%lf,%lf", &u0, &u1, &duration);
    const double t0 = a.simulated ? a.at : run_time;  // on schedule, even if late
    c.kind = Command::Kind::set_inlet_schedule;
    c.schedule = {{t0, u0}, {t0 + duration, u1}};
    st.inlet_follows_runner = true;
  } else if (a.name == "pause") {
    c.kind = Command::Kind::pause;
  } else if (a.name == "resume") {
    c.kind = Command::Kind::resume;
  } else if (a.name == "step") {
    c.kind = Command::Kind::step_once;
  } else if (a.name == "reset") {
    c.kind = Command::Kind::reset;
  } else if (a.name == "record") {
    c.kind = Command::Kind::start_recording;
    c.path = a.value;
  } else if (a.name == "stoprecord") {
    c.kind = Command::Kind::stop_recording;
  } else if (a.name == "snapshot") {
    c.kind = Command::Kind::save_snapshot;
    c.path = a.value;
  } else if (a.name == "slice") {  // x through the depth in m, or "mean"
    c.kind = Command::Kind::set_view_slice;
    c.value = a.value == "mean" ? -1.0 : std::stod(a.value);
    st.slice = slice_at(st, c.value);
  } else {
    e.command = false;
    if (a.name == "say") st.lesson = a.value;
    if (a.name == "screenshot") e.screenshot = a.value;
    if (a.name == "quit") e.quit = true;
  }
  return e;
}

// The frame rates measured while the bed runs: UI frames per 1-s window, view frames, simulated
// time; the first full window after the run began is the reference.
struct FrameRates {
  Clock::time_point window_start = Clock::now();
  int frames = 0;
  double seconds = 0, sim0 = 0, min_fps = 1e300;
  std::size_t counted = 0;
  std::uint64_t view0 = 0;
  int windows = 0;
};

// The UI's frame loop, one function per stage of a frame (docs/architecture.md).
class Frames {
 public:
  Frames(const sim::Case& setup, const UiOptions& options, const UiLayout& layout,
         std::vector<Action> script, std::vector<Action> lesson, Platform& platform, Gl& gl)
      : options_(options),
        layout_(layout),
        script_(std::move(script)),
        lesson_(std::move(lesson)),
        platform_(platform),
        gl_(gl),
        st_(initial_state(setup, options, layout)),
        runner_(st_.run_case, runner_options(options)),  // the bed presets start from this case
        view_(runner_, st_.view) {
    gl_.GenTextures(1, &texture_);
  }

  // Frames until Quit, the window's close, the script's quit or max_seconds; the exit code.
  int run(UiRunStats* stats) {
    while (!quit_ && !platform_.should_close()) {
      const auto frame_start = Clock::now();
      const RunnerStatus status = runner_.status();
      note_running(status);
      upload_view_frame();
      plot_newest_snapshot(status);
      begin_frame();
      const bool view_moved = draw_view();
      PanelResult panel = draw_panels(st_, status, layout_);
      ImGui::Render();
      if (fit_view_to_window() || view_moved || panel.view_changed) view_.set_view(st_.view);
      send_commands(panel, status);
      present(status);
      count_frame_rates(status, stats);
      if (!keep_going()) break;
      // kMaxUiFps at most; the UI never waits for the simulation or the view.
      std::this_thread::sleep_until(frame_start + std::chrono::duration<double>(1.0 / kMaxUiFps));
    }
    runner_.stop();
    return exit_code_;
  }

 private:
  static UiState initial_state(const sim::Case& setup, const UiOptions& options,
                               const UiLayout& layout) {
    UiState st = initial_ui_state(setup, std::thread::hardware_concurrency());
    st.view.caption = true;
    st.view.group_names = sim::tracer_group_names(setup);
    st.view.view_height = setup.output.view_height;
    st.view.width = std::max(64, options.width - static_cast<int>(layout.panel_width));
    st.view.height = std::max(64, options.height - static_cast<int>(layout.status_height));
    return st;
  }
  static RunnerOptions runner_options(const UiOptions& options) {
    RunnerOptions r;
    r.settle = options.settle;
    return r;
  }

  // The wall clock of the script's and max_seconds' times starts when the bed first runs.
  void note_running(const RunnerStatus& status) {
    if (!running_seen_ && status.phase == Phase::running) {
      running_seen_ = true;
      running_since_ = Clock::now();
    }
  }

  // The view renderer's newest frame -> the texture the view window shows.
  void upload_view_frame() {
    const auto frame = view_.frame();
    if (!frame.value || frame.version == shown_frame_) return;
    const render::Image& im = *frame.value;
    gl_.BindTexture(GL_TEXTURE_2D, texture_);
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (im.width != tex_w_ || im.height != tex_h_) {
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, im.width, im.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     im.rgba.data());
      tex_w_ = im.width;
      tex_h_ = im.height;
    } else {
      gl_.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, im.width, im.height, GL_RGBA, GL_UNSIGNED_BYTE,
                        im.rgba.data());
    }
    shown_frame_ = frame.version;
  }

  // The live plots, dP(U), DM and the bubble tracker's regime from the runner's newest snapshot.
  void plot_newest_snapshot(const RunnerStatus& status) {
    const auto snap = runner_.read();
    if (!snap.value || snap.version == plotted_snapshot_ ||
        (status.phase != Phase::running && status.phase != Phase::paused))
      return;
    const sim::Snapshot& s = *snap.value;
    // DM's boxes sit in the bed as it was when the run (or the last reset) began.
    if (status.resets != dm_resets_ || dm_height_ <= 0) {
      dm_height_ = s.diagnostics.bed_height;
      if (status.resets != dm_resets_) st_.dp_curve.clear();  // a new bed: a new curve
      dm_resets_ = status.resets;
    }
    const double dm = dm_height_ > 0
                          ? sim::degree_of_mixing(s, sim::default_sampling_boxes(), dm_height_).dm
                          : std::nan("");
    st_.plots.add(status.run_time, s.diagnostics.pressure_drop, s.diagnostics.bed_height,
                  sim::lacey_index(s, 5, 20), dm);
    if (!s.gas.empty()) {
      st_.dp_curve.add(s.inlet_velocity, s.diagnostics.pressure_drop);
      try {  // the tracker's detection on this snapshot (a 6 x 60 grid: microseconds)
        const sim::BubbleFrame f =
            sim::detect_bubbles(s.gas, s.diagnostics.bed_height, s.angle_deg, s.box.ly,
                                st_.view.bubble_eps > 0 ? st_.view.bubble_eps : 0.8);
        st_.bubbles = static_cast<int>(f.bubbles.size());
        st_.regime = f.slug()                     ? "a slug fills the column: slugging"
                     : !f.bubbles.empty()         ? "bubbling"
                     : s.inlet_velocity < st_.umf ? "no bubbles, U < u_mf: fixed bed"
                                                  : "no bubbles";
      } catch (const std::invalid_argument&) {
        st_.bubbles = -1;
      }
    }
    plotted_snapshot_ = snap.version;
  }

  void begin_frame() {
    ImGui_ImplOpenGL3_NewFrame();
    platform_.new_frame();
    ImGui::NewFrame();
  }

  // The view window left of the panel, with the lesson's step over it; a drag orbits (3-D), the
  // wheel zooms. True when the camera moved.
  bool draw_view() {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(
        ImVec2(io.DisplaySize.x - layout_.panel_width, io.DisplaySize.y - layout_.status_height));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::Begin("view", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoBringToFrontOnFocus);
    if (tex_w_ > 0)
      ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture_)),
                   ImVec2(static_cast<float>(tex_w_), static_cast<float>(tex_h_)));
    else
      ImGui::TextUnformatted("  preparing the bed (pour, settle) ...");
    if (!st_.lesson.empty()) draw_lesson_step();
    bool moved = false;
    if (ImGui::IsWindowHovered()) {
      if (io.MouseWheel != 0) {
        st_.view.zoom = std::clamp(st_.view.zoom * std::pow(1.1, io.MouseWheel), 0.5, 4.0);
        moved = true;
      }
      if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        const ImVec2 d = ImGui::GetMouseDragDelta(ImGuiMouseButton_Left);
        st_.view.three_d = true;
        st_.view.azimuth_deg += 0.3 * d.x;
        st_.view.elevation_deg = std::clamp(st_.view.elevation_deg + 0.3 * d.y, -80.0, 80.0);
        ImGui::ResetMouseDragDelta(ImGuiMouseButton_Left);
        moved = true;
      }
    }
    ImGui::End();
    ImGui::PopStyleVar();
    st_.view_fps = view_.fps();
    return moved;
  }

  // The lesson's current step in a box over the top of the view.
  void draw_lesson_step() const {
    const ImVec2 at = ImGui::GetWindowPos();
    const float w = ImGui::GetWindowWidth() - 24;
    const float size = ImGui::GetFontSize() * 1.35f;
    const ImVec2 text = ImGui::GetFont()->CalcTextSizeA(size, w - 16, w - 16, st_.lesson.c_str());
    ImDrawList* d = ImGui::GetWindowDrawList();
    const ImVec2 lo(at.x + 12, at.y + 34), hi(lo.x + w, lo.y + text.y + 14);
    d->AddRectFilled(lo, hi, IM_COL32(255, 255, 235, 235), 4.0f);
    d->AddRect(lo, hi, IM_COL32(120, 120, 90, 255), 4.0f);
    d->AddText(ImGui::GetFont(), size, ImVec2(lo.x + 8, lo.y + 7), IM_COL32(20, 20, 20, 255),
               st_.lesson.c_str(), nullptr, w - 16);
  }

  // The window's size sets the view's (re-rendered at the new size); true when it changed.
  bool fit_view_to_window() {
    platform_.framebuffer_size(fb_w_, fb_h_);
    const int want_w = std::max(64, fb_w_ - static_cast<int>(layout_.panel_width));
    const int want_h = std::max(64, fb_h_ - static_cast<int>(layout_.status_height));
    if (want_w == st_.view.width && want_h == st_.view.height) return false;
    st_.view.width = want_w;
    st_.view.height = want_h;
    return true;
  }

  // The script's and the lesson's actions due now, then the panels' and theirs to the runner.
  void send_commands(PanelResult& panel, const RunnerStatus& status) {
    // The user's U slider ends a ramp (the script's own u= ends it in take_action); while one
    // runs the slider shows the simulation's U.
    for (const Command& c : panel.commands)
      if (c.kind == Command::Kind::set_inlet_velocity) st_.inlet_follows_runner = false;
    take_due(script_, next_script_, status, panel.commands);
    take_due(lesson_, next_lesson_, status, panel.commands);
    if (st_.inlet_follows_runner) st_.inlet_velocity = static_cast<float>(status.inlet_velocity);
    for (auto& c : panel.commands) runner_.send(std::move(c));
    quit_ = quit_ || panel.quit;
  }

  void take_due(const std::vector<Action>& list, std::size_t& next, const RunnerStatus& status,
                std::vector<Command>& commands) {
    const auto due = [&](const Action& a) {
      return a.simulated ? status.run_time >= a.at : sim::seconds_since(running_since_) >= a.at;
    };
    while (running_seen_ && next < list.size() && due(list[next])) {
      // A screenshot waits for the first view frame (and the actions after it wait in turn).
      if (list[next].name == "screenshot" && tex_w_ == 0) break;
      ActionEffect e = take_action(list[next++], status.run_time, st_);
      if (e.command) commands.push_back(std::move(e.c));
      if (!e.screenshot.empty()) screenshot_ = e.screenshot;
      quit_ = quit_ || e.quit;
    }
  }

  // The drawn UI onto the framebuffer (and into a screenshot when one is due), then shown.
  void present(const RunnerStatus& status) {
    gl_.Viewport(0, 0, fb_w_, fb_h_);
    gl_.ClearColor(0.95f, 0.95f, 0.95f, 1.0f);
    gl_.Clear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (!screenshot_.empty())
      write_screenshot(gl_, fb_w_, fb_h_, screenshot_, runner_.latest(), status);
    screenshot_.clear();
    platform_.swap();
  }

  // The status line's UI fps, and the run's frame-rate statistics into `stats`.
  void count_frame_rates(const RunnerStatus& status, UiRunStats* stats) {
    FrameRates& r = rates_;
    ++r.frames;
    const double dt = sim::seconds_since(r.window_start);
    if (dt <= 1.0) return;
    st_.ui_fps = r.frames / dt;
    if (running_seen_ && status.phase == Phase::running) {
      if (r.windows == 0) {  // the first full window after the run began
        r.sim0 = status.run_time;
        r.view0 = view_.frames_rendered();
      } else {
        r.seconds += dt;
        r.counted += static_cast<std::size_t>(r.frames);
        r.min_fps = std::min(r.min_fps, st_.ui_fps);
        if (stats != nullptr) {
          stats->seconds = r.seconds;
          stats->ui_fps = static_cast<double>(r.counted) / r.seconds;
          stats->ui_fps_min = r.min_fps;
          stats->view_fps = static_cast<double>(view_.frames_rendered() - r.view0) / r.seconds;
          stats->sim_speed = (status.run_time - r.sim0) / r.seconds;
          stats->particle_steps_per_second = status.particle_steps_per_second;
          stats->particles = status.particles;
        }
      }
      ++r.windows;
    }
    r.frames = 0;
    r.window_start = Clock::now();
  }

  // False when the view renderer failed (exit code 1); max_seconds after the bed began running
  // sets quit.
  bool keep_going() {
    if (options_.max_seconds > 0 && running_seen_ &&
        sim::seconds_since(running_since_) > options_.max_seconds)
      quit_ = true;
    if (const std::string e = view_.error(); !e.empty()) {
      std::fprintf(stderr, "error: the view renderer failed: %s\n", e.c_str());
      exit_code_ = 1;
      return false;
    }
    return true;
  }

  const UiOptions& options_;
  const UiLayout& layout_;
  const std::vector<Action> script_, lesson_;  // each runs in its own order
  Platform& platform_;
  Gl& gl_;
  UiState st_;
  Runner runner_;
  ViewRenderer view_;
  GLuint texture_ = 0;
  int tex_w_ = 0, tex_h_ = 0, fb_w_ = 0, fb_h_ = 0;
  std::uint64_t shown_frame_ = 0, plotted_snapshot_ = 0;
  double dm_height_ = 0;  // reference bed height of the DM sampling boxes, m
  int dm_resets_ = 0;
  std::size_t next_script_ = 0, next_lesson_ = 0;
  Clock::time_point running_since_{};
  bool running_seen_ = false;
  std::string screenshot_;
  FrameRates rates_;
  int exit_code_ = 0;
  bool quit_ = false;
};

}  // namespace

int run_ui(const sim::Case& setup, const UiOptions& options, UiRunStats* stats) {
  std::vector<Action> script, lesson;
  UiLayout layout;
  try {
    script = parse_script(options.script);
    if (!options.lesson.empty()) lesson = parse_lesson(options.lesson);
    layout = load_ui_layout();
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  // Mesa's software renderer draws with one rasterizer thread per core by default; beside the
  // simulation, the view renderer and the UI those threads only contend (measured on the demo
  // case, 2 cores: 0.73x real time with the default, 0.81x with one). A user's setting stands.
  setenv("LP_NUM_THREADS", "1", 0);
  Platform platform;
  Gl gl;
  if (const int code = open_platform(options.offscreen, options.width, options.height, setup.source,
                                     platform, gl);
      code != 0)
    return code;
  start_imgui(platform, layout, options.height);
  int exit_code = 0;
  {
    Frames frames(setup, options, layout, std::move(script), std::move(lesson), platform, gl);
    exit_code = frames.run(stats);
  }
  stop_imgui(platform);
  return exit_code;
}

}  // namespace app
