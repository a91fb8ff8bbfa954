#include "app/ui/window.h"

#include "sim/analysis.h"
#include "sim/analysis/bubbles.h"
#include "sim/analysis/mixing.h"
#include "sim/clock.h"
#include "sim/step.h"

#include "render/scene.h"

#include "app/run/data_paths.h"
#include "app/ui/panels.h"
#include "app/ui/runner.h"
#include "app/ui/script.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include <GL/gl.h>
#include <algorithm>
#include <atomic>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

namespace app {

namespace {

using sim::Clock;
constexpr double kMaxViewFps = 20;  // view frames per second, at most
// UI frames per second, at most: above 30 (smooth controls) and no more, since on 2 cores every
// UI frame drawn by the software renderer is time the simulation does not get.
constexpr double kMaxUiFps = 34;

// --- The view renderer thread ---

class ViewRenderer {
 public:
  ViewRenderer(const Runner& runner, const render::ViewOptions& view)
      : runner_(runner), view_(view) {
    view_.backend = sim::RenderBackend::egl;  // beside the GLFW/GLX window (toolchain.md 3, 7)
    thread_ = std::thread([this] { run(); });
  }
  ~ViewRenderer() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  void set_view(const render::ViewOptions& view) {
    std::lock_guard lock(mutex_);
    view_ = view;
    view_.backend = sim::RenderBackend::egl;
    ++view_version_;
  }
  Mailbox<render::Image>::Entry frame() const { return frames_.read(); }
  double fps() const { return fps_.load(); }
  std::uint64_t frames_rendered() const { return frames_.version(); }
  std::string error() const {
    std::lock_guard lock(mutex_);
    return error_;
  }

 private:
  void run() {
    try {
      std::unique_ptr<render::Scene> scene;
      std::uint64_t shown_snapshot = 0, shown_view = 0;
      auto window_start = Clock::now();
      auto last_render = Clock::now() - std::chrono::seconds(1);
      int frames_in_window = 0;
      while (!stop_) {
        const auto snap = runner_.read();
        render::ViewOptions view;
        std::uint64_t view_version;
        {
          std::lock_guard lock(mutex_);
          view = view_;
          view_version = view_version_;
        }
        if (!snap.value || (snap.version == shown_snapshot && view_version == shown_view)) {
          std::this_thread::sleep_for(std::chrono::milliseconds(4));
          continue;
        }
        // At most kMaxViewFps frames a second: on 2 cores an unthrottled software renderer
        // takes the time the UI thread needs to stay above 30 fps.
        const auto since_last = Clock::now() - last_render;
        if (since_last < std::chrono::duration<double>(1.0 / kMaxViewFps)) {
          std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / kMaxViewFps) -
                                      since_last);
          continue;
        }
        last_render = Clock::now();
        if (!scene)
          scene = std::make_unique<render::Scene>(view);
        else if (view_version != shown_view)
          scene->set_options(view);
        frames_.publish(std::make_shared<const render::Image>(scene->render(*snap.value)));
        shown_snapshot = snap.version;
        shown_view = view_version;
        ++frames_in_window;
        const double dt = sim::seconds_since(window_start);
        if (dt > 1.0) {
          fps_ = frames_in_window / dt;
          frames_in_window = 0;
          window_start = Clock::now();
        }
      }
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      error_ = e.what();
    }
  }

  const Runner& runner_;
  mutable std::mutex mutex_;
  render::ViewOptions view_;
  std::uint64_t view_version_ = 1;
  std::string error_;
  Mailbox<render::Image> frames_;
  std::atomic<double> fps_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// --- GL entry points of the UI context (not the process's first libGL, which is OSMesa) ---

// Loaded through the window's (GLFW) or the pbuffer's (EGL) own loader.
struct Gl {
  void (*GenTextures)(GLsizei, GLuint*) = nullptr;
  void (*BindTexture)(GLenum, GLuint) = nullptr;
  void (*TexParameteri)(GLenum, GLenum, GLint) = nullptr;
  void (*TexImage2D)(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum,
                     const void*) = nullptr;
  void (*TexSubImage2D)(GLenum, GLint, GLint, GLint, GLsizei, GLsizei, GLenum, GLenum,
                        const void*) = nullptr;
  void (*PixelStorei)(GLenum, GLint) = nullptr;
  void (*ReadPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*) = nullptr;
  void (*Viewport)(GLint, GLint, GLsizei, GLsizei) = nullptr;
  void (*ClearColor)(GLfloat, GLfloat, GLfloat, GLfloat) = nullptr;
  void (*Clear)(GLbitfield) = nullptr;
  using Loader = void* (*)(const char*);
  Loader loader = nullptr;
  template <class F>
  void load(F& f, const char* name) {
    f = reinterpret_cast<F>(loader(name));
    if (f == nullptr) throw std::runtime_error(std::string("no GL function ") + name);
  }
  void load_all(Loader l) {
    loader = l;
    load(GenTextures, "glGenTextures");
    load(BindTexture, "glBindTexture");
    load(TexParameteri, "glTexParameteri");
    load(TexImage2D, "glTexImage2D");
    load(TexSubImage2D, "glTexSubImage2D");
    load(PixelStorei, "glPixelStorei");
    load(ReadPixels, "glReadPixels");
    load(Viewport, "glViewport");
    load(ClearColor, "glClearColor");
    load(Clear, "glClear");
  }
};

void write_screenshot(const Gl& gl, int w, int h, const std::string& path,
                      const std::shared_ptr<const sim::Snapshot>& snap,
                      const RunnerStatus& status) {
  render::Image image;
  image.width = w;
  image.height = h;
  std::vector<std::uint8_t> rows(static_cast<std::size_t>(w) * h * 4);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  image.rgba.resize(rows.size());
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h; ++y)
    std::copy_n(rows.data() + static_cast<std::size_t>(h - 1 - y) * row, row,
                image.rgba.data() + static_cast<std::size_t>(y) * row);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  render::write_png(image, path);
  nlohmann::json j = {{"run_time", status.run_time},
                      {"angle_deg", status.angle_deg},
                      {"inlet_velocity", status.inlet_velocity},
                      {"phase", name_of(status.phase)}};
  if (snap && snap->size() > 0) {
    double my = 0, mz = 0;
    for (std::size_t i = 0; i < snap->size(); ++i) {
      my += snap->y[i];
      mz += snap->z[i];
    }
    j["particles"] = snap->size();
    j["mean_y"] = my / static_cast<double>(snap->size());
    j["mean_z"] = mz / static_cast<double>(snap->size());
    j["snapshot_angle_deg"] = snap->angle_deg;
  }
  std::ofstream(path + ".json") << j.dump(2) << "\n";
}

// Where the UI is drawn: a GLFW window (events, vsync-less swap) or an EGL pbuffer (offscreen).
struct Platform {
  GLFWwindow* window = nullptr;
  std::unique_ptr<render::HeadlessContext> pbuffer;
  int width = 0, height = 0;
  Clock::time_point last_frame = Clock::now();

  bool should_close() const { return window != nullptr && glfwWindowShouldClose(window); }
  void new_frame() {
    if (window != nullptr) {
      glfwPollEvents();
      ImGui_ImplGlfw_NewFrame();
    } else {  // no platform backend: size and clock by hand (ImGui 1.86 API)
      ImGuiIO& io = ImGui::GetIO();
      io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
      const auto now = Clock::now();
      io.DeltaTime = std::max(1e-4f, std::chrono::duration<float>(now - last_frame).count());
      last_frame = now;
    }
  }
  void framebuffer_size(int& w, int& h) const {
    if (window != nullptr) {
      glfwGetFramebufferSize(window, &w, &h);
    } else {
      w = width;
      h = height;
    }
  }
  void swap() {
    if (window != nullptr) glfwSwapBuffers(window);
  }
  void shutdown() {
    if (window != nullptr) {
      ImGui_ImplGlfw_Shutdown();
      glfwDestroyWindow(window);
      glfwTerminate();
    }
    pbuffer.reset();
  }
};

// A font legible on a projector instead of ImGui's 13-pixel bitmap font: assets/fonts/ui.ttf if
// there is one (a user's choice), else Debian's DejaVu Sans (fonts-dejavu-core, installed by the
// setup script), at 15 px for a 720-line window up to 22 px at 1080 lines and above; without
// either, the built-in font.
void load_ui_font(const UiLayout& layout, int window_height) {
  const std::filesystem::path font = text_font(layout.font);
  if (font.empty()) return;
  if (!std::filesystem::exists(font)) {
    std::fprintf(stderr,
                 "warning: font %s (assets/ui/layout.toml font.file) not found; the UI uses "
                 "ImGui's own\n",
                 font.c_str());
    return;
  }
  ImGui::GetIO().Fonts->AddFontFromFileTTF(font.c_str(), layout.font_size(window_height));
}

void* glfw_proc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }
void* egl_proc(const char* name) {
  return render::HeadlessContext::proc_address(sim::RenderBackend::egl, name);
}

}  // namespace

int run_ui(const sim::Case& setup, const UiOptions& options, UiRunStats* stats) {
  std::vector<Action> script, lesson;  // each runs in its own order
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
  if (options.offscreen) {
    platform.pbuffer = std::make_unique<render::HeadlessContext>(sim::RenderBackend::egl,
                                                                 options.width, options.height);
    platform.width = options.width;
    platform.height = options.height;
    gl.load_all(egl_proc);
  } else {
    const char* display = std::getenv("DISPLAY");
    const bool no_display = (display == nullptr || *display == '\0');
    glfwSetErrorCallback([](int code, const char* text) {
      std::fprintf(stderr, "GLFW error %d: %s\n", code, text);
    });
    if (no_display || !glfwInit()) {
      std::fprintf(stderr,
                   "error: `fluidbed ui` needs a display (%s). Without one, run it under a "
                   "virtual X server:\n  xvfb-run -a -s \"-screen 0 1600x900x24\" fluidbed ui "
                   "%s\nor use the headless commands:\n  fluidbed run CASE --out DIR   (frames, "
                   "movie.mp4, ParaView files)\n  fluidbed render DIR           (frames again, "
                   "other view options)\n",
                   no_display ? "DISPLAY is not set" : "GLFW could not open it",
                   setup.source.c_str());
      return 2;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    platform.window = glfwCreateWindow(options.width, options.height,
                                       "FluidBed - inclined fluidized bed", nullptr, nullptr);
    if (platform.window == nullptr) {
      std::fprintf(stderr, "error: could not open a GL 3.3 core window on DISPLAY=%s\n", display);
      glfwTerminate();
      return 2;
    }
    glfwMakeContextCurrent(platform.window);
    glfwSwapInterval(0);  // paced below: Xvfb has no vsync
    gl.load_all(glfw_proc);
  }

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsLight();
  load_ui_font(layout, options.height);
  if (platform.window != nullptr) ImGui_ImplGlfw_InitForOpenGL(platform.window, true);
  ImGui_ImplOpenGL3_Init("#version 330");

  UiState st = initial_ui_state(setup, std::thread::hardware_concurrency());
  st.view.caption = true;
  st.view.group_names = sim::tracer_group_names(setup);
  st.view.view_height = setup.output.view_height;
  st.view.width = std::max(64, options.width - static_cast<int>(layout.panel_width));
  st.view.height = std::max(64, options.height - static_cast<int>(layout.status_height));

  RunnerOptions runner_options;
  runner_options.settle = options.settle;
  Runner runner(st.run_case, runner_options);  // the bed presets start from the same case
  ViewRenderer view(runner, st.view);

  GLuint texture = 0;
  gl.GenTextures(1, &texture);
  int tex_w = 0, tex_h = 0;
  std::uint64_t shown_frame = 0, plotted_snapshot = 0;
  double dm_height = 0;  // reference bed height of the DM sampling boxes, m
  int dm_resets = 0;
  std::size_t next_action = 0;
  Clock::time_point running_since{};
  bool running_seen = false;
  std::size_t next_lesson = 0;
  auto fps_start = Clock::now();
  int fps_frames = 0;
  int exit_code = 0;
  bool quit = false;

  // Measured while the bed runs: UI frames per 1-s window, view frames, simulated time.
  double stat_seconds = 0, stat_sim0 = 0, stat_min_fps = 1e300;
  std::size_t stat_frames = 0;
  std::uint64_t stat_view0 = 0;
  double stat_psteps = 0;
  int stat_windows = 0;
  while (!quit && !platform.should_close()) {
    const auto frame_start = Clock::now();
    const RunnerStatus status = runner.status();
    if (!running_seen && status.phase == Phase::running) {
      running_seen = true;
      running_since = Clock::now();
    }

    // Newest rendered view -> texture.
    const auto frame = view.frame();
    if (frame.value && frame.version != shown_frame) {
      const render::Image& im = *frame.value;
      gl.BindTexture(GL_TEXTURE_2D, texture);
      gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
      if (im.width != tex_w || im.height != tex_h) {
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, im.width, im.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                      im.rgba.data());
        tex_w = im.width;
        tex_h = im.height;
      } else {
        gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, im.width, im.height, GL_RGBA, GL_UNSIGNED_BYTE,
                         im.rgba.data());
      }
      shown_frame = frame.version;
    }
    // Live plots from each new snapshot.
    const auto snap = runner.read();
    if (snap.value && snap.version != plotted_snapshot &&
        (status.phase == Phase::running || status.phase == Phase::paused)) {
      const sim::Snapshot& s = *snap.value;
      // DM's boxes sit in the bed as it was when the run (or the last reset) began.
      if (status.resets != dm_resets || dm_height <= 0) {
        dm_height = s.diagnostics.bed_height;
        if (status.resets != dm_resets) st.dp_curve.clear();  // a new bed: a new curve
        dm_resets = status.resets;
      }
      const double dm = dm_height > 0
                            ? sim::degree_of_mixing(s, sim::default_sampling_boxes(), dm_height).dm
                            : std::nan("");
      st.plots.add(status.run_time, s.diagnostics.pressure_drop, s.diagnostics.bed_height,
                   sim::lacey_index(s, 5, 20), dm);
      if (!s.gas.empty()) {
        st.dp_curve.add(s.inlet_velocity, s.diagnostics.pressure_drop);
        try {  // the tracker's detection on this snapshot (a 6 x 60 grid: microseconds)
          const sim::BubbleFrame f =
              sim::detect_bubbles(s.gas, s.diagnostics.bed_height, s.angle_deg, s.box.ly,
                                  st.view.bubble_eps > 0 ? st.view.bubble_eps : 0.8);
          st.bubbles = static_cast<int>(f.bubbles.size());
          st.regime = f.slug()                    ? "a slug fills the column: slugging"
                      : !f.bubbles.empty()        ? "bubbling"
                      : s.inlet_velocity < st.umf ? "no bubbles, U < u_mf: fixed bed"
                                                  : "no bubbles";
        } catch (const std::invalid_argument&) {
          st.bubbles = -1;
        }
      }
      plotted_snapshot = snap.version;
    }

    ImGui_ImplOpenGL3_NewFrame();
    platform.new_frame();
    ImGui::NewFrame();
    const ImGuiIO& io = ImGui::GetIO();
    // The view: left of the panel; drag orbits (3-D), the wheel zooms.
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(
        ImVec2(io.DisplaySize.x - layout.panel_width, io.DisplaySize.y - layout.status_height));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::Begin("view", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoBringToFrontOnFocus);
    if (tex_w > 0)
      ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture)),
                   ImVec2(static_cast<float>(tex_w), static_cast<float>(tex_h)));
    else
      ImGui::TextUnformatted("  preparing the bed (pour, settle) ...");
    if (!st.lesson.empty()) {  // the lesson's step, over the top of the view
      const ImVec2 at = ImGui::GetWindowPos();
      const float w = ImGui::GetWindowWidth() - 24;
      const float size = ImGui::GetFontSize() * 1.35f;
      const ImVec2 text = ImGui::GetFont()->CalcTextSizeA(size, w - 16, w - 16, st.lesson.c_str());
      ImDrawList* d = ImGui::GetWindowDrawList();
      const ImVec2 lo(at.x + 12, at.y + 34), hi(lo.x + w, lo.y + text.y + 14);
      d->AddRectFilled(lo, hi, IM_COL32(255, 255, 235, 235), 4.0f);
      d->AddRect(lo, hi, IM_COL32(120, 120, 90, 255), 4.0f);
      d->AddText(ImGui::GetFont(), size, ImVec2(lo.x + 8, lo.y + 7), IM_COL32(20, 20, 20, 255),
                 st.lesson.c_str(), nullptr, w - 16);
    }
    bool view_changed = false;
    if (ImGui::IsWindowHovered()) {
      if (io.MouseWheel != 0) {
        st.view.zoom = std::clamp(st.view.zoom * std::pow(1.1, io.MouseWheel), 0.5, 4.0);
        view_changed = true;
      }
      if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        const ImVec2 d = ImGui::GetMouseDragDelta(ImGuiMouseButton_Left);
        st.view.three_d = true;
        st.view.azimuth_deg += 0.3 * d.x;
        st.view.elevation_deg = std::clamp(st.view.elevation_deg + 0.3 * d.y, -80.0, 80.0);
        ImGui::ResetMouseDragDelta(ImGuiMouseButton_Left);
        view_changed = true;
      }
    }
    ImGui::End();
    ImGui::PopStyleVar();
    st.view_fps = view.fps();
    PanelResult panel = draw_panels(st, status, layout);
    ImGui::Render();

    // The window size sets the view size (re-rendered at the new size).
    int fb_w = 0, fb_h = 0;
    platform.framebuffer_size(fb_w, fb_h);
    const int want_w = std::max(64, fb_w - static_cast<int>(layout.panel_width));
    const int want_h = std::max(64, fb_h - static_cast<int>(layout.status_height));
    if (want_w != st.view.width || want_h != st.view.height) {
      st.view.width = want_w;
      st.view.height = want_h;
      view_changed = true;
    }
    if (panel.view_changed || view_changed) view.set_view(st.view);

    // Script actions due now, through the same command path as the panels.
    std::string screenshot;
    const auto due = [&](const Action& a) {
      return a.simulated ? status.run_time >= a.at : sim::seconds_since(running_since) >= a.at;
    };
    const auto run_due = [&](const std::vector<Action>& list, std::size_t& next) {
      while (running_seen && next < list.size() && due(list[next])) {
        // A screenshot waits for the first view frame (and the actions after it wait in turn).
        if (list[next].name == "screenshot" && tex_w == 0) break;
        const Action& a = list[next++];
        Command c;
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
          const double t0 = a.simulated ? a.at : status.run_time;  // on schedule, even if late
          c.kind = Command::Kind::set_inlet_schedule;
          c.schedule = {{t0, u0}, {t0 + duration, u1}};
          st.inlet_follows_runner = true;
        } else if (a.name == "say") {
          st.lesson = a.value;
          continue;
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
        } else if (a.name == "screenshot") {
          screenshot = a.value;
          continue;
        } else if (a.name == "quit") {
          quit = true;
          continue;
        }
        panel.commands.push_back(c);
      }
    };
    // The user's U slider ends a ramp (the script's own u= ends it in run_due); while one runs
    // the slider shows the simulation's U.
    for (const Command& c : panel.commands)
      if (c.kind == Command::Kind::set_inlet_velocity) st.inlet_follows_runner = false;
    run_due(script, next_action);
    run_due(lesson, next_lesson);
    if (st.inlet_follows_runner) st.inlet_velocity = static_cast<float>(status.inlet_velocity);
    for (auto& c : panel.commands) runner.send(std::move(c));
    quit = quit || panel.quit;

    gl.Viewport(0, 0, fb_w, fb_h);
    gl.ClearColor(0.95f, 0.95f, 0.95f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (!screenshot.empty()) write_screenshot(gl, fb_w, fb_h, screenshot, runner.latest(), status);
    platform.swap();

    ++fps_frames;
    const double fps_dt = sim::seconds_since(fps_start);
    if (fps_dt > 1.0) {
      st.ui_fps = fps_frames / fps_dt;
      if (running_seen && status.phase == Phase::running) {
        if (stat_windows == 0) {  // the first full window after the run began
          stat_sim0 = status.run_time;
          stat_view0 = view.frames_rendered();
        } else {
          stat_seconds += fps_dt;
          stat_frames += static_cast<std::size_t>(fps_frames);
          stat_min_fps = std::min(stat_min_fps, st.ui_fps);
          stat_psteps = status.particle_steps_per_second;
          if (stats != nullptr) {
            stats->seconds = stat_seconds;
            stats->ui_fps = static_cast<double>(stat_frames) / stat_seconds;
            stats->ui_fps_min = stat_min_fps;
            stats->view_fps =
                static_cast<double>(view.frames_rendered() - stat_view0) / stat_seconds;
            stats->sim_speed = (status.run_time - stat_sim0) / stat_seconds;
            stats->particle_steps_per_second = stat_psteps;
            stats->particles = status.particles;
          }
        }
        ++stat_windows;
      }
      fps_frames = 0;
      fps_start = Clock::now();
    }
    if (options.max_seconds > 0 && running_seen &&
        sim::seconds_since(running_since) > options.max_seconds)
      quit = true;
    if (const std::string e = view.error(); !e.empty()) {
      std::fprintf(stderr, "error: the view renderer failed: %s\n", e.c_str());
      exit_code = 1;
      break;
    }
    // kMaxUiFps at most; the UI never waits for the simulation or the view.
    std::this_thread::sleep_until(frame_start + std::chrono::duration<double>(1.0 / kMaxUiFps));
  }
  runner.stop();
  ImGui_ImplOpenGL3_Shutdown();
  platform.shutdown();
  ImGui::DestroyContext();
  return exit_code;
}

}  // namespace app
