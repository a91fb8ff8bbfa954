// HeadlessContext: an OpenGL context with no X server, for VTK's vtkGenericOpenGLRenderWindow.
//
// Two backends, both Mesa's software rasteriser (llvmpipe) here:
//   osmesa - OSMesa rendering into client memory (the mandated package);
//   egl    - EGL on Mesa's surfaceless platform, a pbuffer surface.
// Debian's VTK 9.1 is built for GLX only: its GLEW asks glXGetProcAddressARB for every entry point
// and glxewInit for the GLX extensions. headless_context.cpp therefore defines both symbols (the
// executable must export them: ENABLE_EXPORTS) and answers from the backend of the context that is
// current (measured with Debian 12's VTK 9.1 and Mesa: without them VTK finds no GL entry points
// on an OSMesa or EGL context). One process may use either backend, one
// context per thread; a context is used by the thread that made it.
#pragma once

#include "sim/output_choices.h"

#include <memory>
#include <string>
#include <string_view>

namespace render {

std::string_view backend_name(sim::RenderBackend backend);

class HeadlessContext {
 public:
  // Throws std::runtime_error naming the backend and what failed.
  HeadlessContext(sim::RenderBackend backend, int width, int height);
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  void make_current();
  void resize(int width, int height);  // the drawable; the context and its objects are kept
  sim::RenderBackend backend() const { return backend_; }
  int width() const { return width_; }
  int height() const { return height_; }
  std::string gl_version() const;  // GL_VERSION and GL_RENDERER of the current context
  // A GL entry point of this backend (OSMesaGetProcAddress / eglGetProcAddress), for code that
  // draws into the context itself (the offscreen UI).
  static void* proc_address(sim::RenderBackend backend, const char* name);

 private:
  struct Impl;
  sim::RenderBackend backend_;
  int width_, height_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
