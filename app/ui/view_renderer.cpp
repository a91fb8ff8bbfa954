#include "app/ui/view_renderer.h"

#include "sim/clock.h"

#include <chrono>
#include <memory>

namespace app {

namespace {

using sim::Clock;
constexpr double kMaxViewFps = 20;  // view frames per second, at most

}  // namespace

void ViewRenderer::run() {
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
        std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / kMaxViewFps) - since_last);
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

}  // namespace app
