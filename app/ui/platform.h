// Where the UI is drawn and the GL it draws with: a GLFW window (GL 3.3 core, events) or an EGL
// pbuffer (offscreen, for the rendered-UI test and `fluidbed bench ui`), the GL entry points of
// that context (not the process's first libGL, which is OSMesa), the UI font, and the screenshot.
#pragma once

#include "sim/case.h"
#include "sim/clock.h"
#include "sim/snapshot.h"

#include "render/headless_context.h"

#include "app/ui/layout.h"
#include "app/ui/runner.h"

#include <GL/gl.h>
#include <memory>
#include <stdexcept>
#include <string>

struct GLFWwindow;

namespace app {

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

struct Platform {
  GLFWwindow* window = nullptr;
  std::unique_ptr<render::HeadlessContext> pbuffer;
  int width = 0, height = 0;
  sim::Clock::time_point last_frame = sim::Clock::now();

  bool should_close() const;
  void new_frame();  // events, the platform backend's frame (or size and clock by hand)
  void framebuffer_size(int& w, int& h) const;
  void swap();
  void shutdown();
};

// Opens a width x height window (or, offscreen, an EGL pbuffer) and loads its GL entry points
// into `gl`. Returns 0, or the exit code 2 after a message that names what is missing (a display,
// GL 3.3) and the headless commands (`case_file` in the xvfb-run line).
int open_platform(bool offscreen, int width, int height, const std::string& case_file,
                  Platform& platform, Gl& gl);

// Dear ImGui on the platform: context, style, the layout's font, the GLFW and OpenGL3 backends.
void start_imgui(const Platform& platform, const UiLayout& layout, int window_height);
void stop_imgui(Platform& platform);

// The drawn UI (w x h from the current framebuffer) as a PNG at `path`, and PATH.json with the
// run time, the controls and the mean particle position of `snap`.
void write_screenshot(const Gl& gl, int w, int h, const std::string& path,
                      const std::shared_ptr<const sim::Snapshot>& snap, const RunnerStatus& status);

}  // namespace app
