#include "render/headless_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <stdexcept>
#include <vector>

namespace render {

namespace {

// The backend of the context current on this thread; the GLEW interposers below ask it.
thread_local sim::RenderBackend current_backend = sim::RenderBackend::osmesa;
thread_local bool any_current = false;

}  // namespace

}  // namespace render

// --- Interposers for Debian's GLX-built GLEW (exported from the executable) ---
//
// GLEW resolves every GL entry point through glXGetProcAddressARB. With OSMesa it must get
// OSMesa's own functions (glvnd's stubs cannot see an OSMesa context: GLEW then finds no GL version
// and VTK crashes); with EGL, eglGetProcAddress gives the right ones. glxewInit would query a GLX
// display that does not exist and log "GLEW could not be initialized" on every frame.
extern "C" {
__attribute__((visibility("default"))) void (*glXGetProcAddressARB(const unsigned char* name))() {
  const char* n = reinterpret_cast<const char*>(name);
  if (render::any_current && render::current_backend == sim::RenderBackend::egl)
    return reinterpret_cast<void (*)()>(eglGetProcAddress(n));
  return reinterpret_cast<void (*)()>(OSMesaGetProcAddress(n));
}
__attribute__((visibility("default"))) unsigned int glxewInit() { return 0; }  // GLEW_OK
}

namespace render {

std::string_view backend_name(sim::RenderBackend backend) {
  return backend == sim::RenderBackend::osmesa ? "osmesa" : "egl";
}

struct HeadlessContext::Impl {
  // OSMesa
  OSMesaContext osmesa = nullptr;
  std::vector<unsigned char> buffer;
  // EGL
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLConfig config = nullptr;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;
};

namespace {

[[noreturn]] void fail(sim::RenderBackend backend, const std::string& what) {
  throw std::runtime_error(std::string("headless GL (") + std::string(backend_name(backend)) +
                           "): " + what);
}

std::string egl_error() {
  char text[32];
  std::snprintf(text, sizeof text, "EGL error 0x%04x", static_cast<unsigned>(eglGetError()));
  return text;
}

EGLSurface make_pbuffer(EGLDisplay display, EGLConfig config, int width, int height) {
  const EGLint attributes[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
  return eglCreatePbufferSurface(display, config, attributes);
}

}  // namespace

HeadlessContext::HeadlessContext(sim::RenderBackend backend, int width, int height)
    : backend_(backend), width_(width), height_(height), impl_(std::make_unique<Impl>()) {
  if (width < 1 || height < 1) fail(backend, "width and height must be >= 1 pixel");
  if (backend == sim::RenderBackend::osmesa) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              2,
                              0};
    impl_->osmesa = OSMesaCreateContextAttribs(attributes, nullptr);
    if (impl_->osmesa == nullptr)
      fail(backend, "OSMesaCreateContextAttribs failed (is libosmesa6 installed?)");
  } else {
    const auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display == nullptr) fail(backend, "no eglGetPlatformDisplayEXT");
    impl_->display =
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (impl_->display == EGL_NO_DISPLAY || !eglInitialize(impl_->display, &major, &minor))
      fail(backend, "no surfaceless display (is libegl-mesa0 installed?): " + egl_error());
    const EGLint config_attributes[] = {EGL_SURFACE_TYPE,
                                        EGL_PBUFFER_BIT,
                                        EGL_RED_SIZE,
                                        8,
                                        EGL_GREEN_SIZE,
                                        8,
                                        EGL_BLUE_SIZE,
                                        8,
                                        EGL_ALPHA_SIZE,
                                        8,
                                        EGL_DEPTH_SIZE,
                                        24,
                                        EGL_STENCIL_SIZE,
                                        8,
                                        EGL_RENDERABLE_TYPE,
                                        EGL_OPENGL_BIT,
                                        EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(impl_->display, config_attributes, &impl_->config, 1, &count) || count < 1)
      fail(backend, "no RGBA8/depth24/stencil8 pbuffer config: " + egl_error());
    if (!eglBindAPI(EGL_OPENGL_API)) fail(backend, "eglBindAPI(OpenGL): " + egl_error());
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                         3,
                                         EGL_CONTEXT_MINOR_VERSION,
                                         2,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_NONE};
    impl_->context =
        eglCreateContext(impl_->display, impl_->config, EGL_NO_CONTEXT, context_attributes);
    if (impl_->context == EGL_NO_CONTEXT)
      fail(backend, "eglCreateContext(3.2 core): " + egl_error());
  }
  resize(width, height);
}

HeadlessContext::~HeadlessContext() {
  if (backend_ == sim::RenderBackend::osmesa) {
    if (impl_->osmesa != nullptr) OSMesaDestroyContext(impl_->osmesa);
  } else if (impl_->display != EGL_NO_DISPLAY) {
    eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (impl_->surface != EGL_NO_SURFACE) eglDestroySurface(impl_->display, impl_->surface);
    if (impl_->context != EGL_NO_CONTEXT) eglDestroyContext(impl_->display, impl_->context);
    eglTerminate(impl_->display);
  }
  any_current = false;
}

void HeadlessContext::resize(int width, int height) {
  if (width < 1 || height < 1) fail(backend_, "width and height must be >= 1 pixel");
  width_ = width;
  height_ = height;
  if (backend_ == sim::RenderBackend::osmesa) {
    impl_->buffer.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  } else {
    if (impl_->surface != EGL_NO_SURFACE) {
      eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroySurface(impl_->display, impl_->surface);
    }
    impl_->surface = make_pbuffer(impl_->display, impl_->config, width, height);
    if (impl_->surface == EGL_NO_SURFACE)
      fail(backend_, "eglCreatePbufferSurface(" + std::to_string(width) + "x" +
                         std::to_string(height) + "): " + egl_error());
  }
  make_current();
}

void HeadlessContext::make_current() {
  if (backend_ == sim::RenderBackend::osmesa) {
    if (!OSMesaMakeCurrent(impl_->osmesa, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_))
      fail(backend_, "OSMesaMakeCurrent failed");
  } else if (!eglMakeCurrent(impl_->display, impl_->surface, impl_->surface, impl_->context)) {
    fail(backend_, "eglMakeCurrent: " + egl_error());
  }
  current_backend = backend_;
  any_current = true;
}

void* HeadlessContext::proc_address(sim::RenderBackend backend, const char* name) {
  return backend == sim::RenderBackend::osmesa ? reinterpret_cast<void*>(OSMesaGetProcAddress(name))
                                               : reinterpret_cast<void*>(eglGetProcAddress(name));
}

std::string HeadlessContext::gl_version() const {
  using GetString = const unsigned char* (*)(unsigned int);
  const auto get_string = reinterpret_cast<GetString>(backend_ == sim::RenderBackend::osmesa
                                                          ? OSMesaGetProcAddress("glGetString")
                                                          : eglGetProcAddress("glGetString"));
  if (get_string == nullptr) return "?";
  const auto* version = get_string(GL_VERSION);
  const auto* renderer = get_string(GL_RENDERER);
  return std::string(version ? reinterpret_cast<const char*>(version) : "(null)") + ", " +
         (renderer ? reinterpret_cast<const char*>(renderer) : "(null)");
}

}  // namespace render
