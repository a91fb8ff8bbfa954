// The UI's view renderer: a thread of its own that owns a headless EGL context and a
// render::Scene, draws the runner's newest snapshot at most kMaxViewFps times a second and
// publishes the RGBA frames for the UI thread to upload (a latest-value mailbox each way).
#pragma once

#include "render/image.h"
#include "render/scene.h"

#include "app/ui/runner.h"

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

namespace app {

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
  void run();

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

}  // namespace app
