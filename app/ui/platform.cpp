#include "app/ui/platform.h"

#include "app/run/data_paths.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

namespace app {

namespace {

using sim::Clock;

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

bool Platform::should_close() const { return window != nullptr && glfwWindowShouldClose(window); }
void Platform::new_frame() {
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
void Platform::framebuffer_size(int& w, int& h) const {
  if (window != nullptr) {
    glfwGetFramebufferSize(window, &w, &h);
  } else {
    w = width;
    h = height;
  }
}
void Platform::swap() {
  if (window != nullptr) glfwSwapBuffers(window);
}
void Platform::shutdown() {
  if (window != nullptr) {
    ImGui_ImplGlfw_Shutdown();
    glfwDestroyWindow(window);
    glfwTerminate();
  }
  pbuffer.reset();
}

int open_platform(bool offscreen, int width, int height, const std::string& case_file,
                  Platform& platform, Gl& gl) {
  if (offscreen) {
    platform.pbuffer =
        std::make_unique<render::HeadlessContext>(sim::RenderBackend::egl, width, height);
    platform.width = width;
    platform.height = height;
    gl.load_all(egl_proc);
    return 0;
  }
  const char* display = std::getenv("DISPLAY");
  const bool no_display = (display == nullptr || *display == '\0');
  glfwSetErrorCallback(
      [](int code, const char* text) { std::fprintf(stderr, "GLFW error %d: %s\n", code, text); });
  if (no_display || !glfwInit()) {
    std::fprintf(stderr,
                 "error: `fluidbed ui` needs a display (%s). Without one, run it under a "
                 "virtual X server:\n  xvfb-run -a -s \"-screen 0 1600x900x24\" fluidbed ui "
                 "%s\nor use the headless commands:\n  fluidbed run CASE --out DIR   (frames, "
                 "movie.mp4, ParaView files)\n  fluidbed render DIR           (frames again, "
                 "other view options)\n",
                 no_display ? "DISPLAY is not set" : "GLFW could not open it", case_file.c_str());
    return 2;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  platform.window =
      glfwCreateWindow(width, height, "FluidBed - inclined fluidized bed", nullptr, nullptr);
  if (platform.window == nullptr) {
    std::fprintf(stderr, "error: could not open a GL 3.3 core window on DISPLAY=%s\n", display);
    glfwTerminate();
    return 2;
  }
  glfwMakeContextCurrent(platform.window);
  glfwSwapInterval(0);  // paced by the frame loop: Xvfb has no vsync
  gl.load_all(glfw_proc);
  return 0;
}

void start_imgui(const Platform& platform, const UiLayout& layout, int window_height) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsLight();
  load_ui_font(layout, window_height);
  if (platform.window != nullptr) ImGui_ImplGlfw_InitForOpenGL(platform.window, true);
  ImGui_ImplOpenGL3_Init("#version 330");
}

void stop_imgui(Platform& platform) {
  ImGui_ImplOpenGL3_Shutdown();
  platform.shutdown();
  ImGui::DestroyContext();
}

}  // namespace app
