// `fluidbed bench ui`: the offscreen UI on each case, and beside it the same bed and script with
// the simulation thread alone (no UI, no view), so that what the UI costs the simulation is
// measured rather than guessed from a different headless run.
#include "sim/clock.h"

#include "app/ui/runner.h"
#include "app/ui/window.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

namespace app {
namespace {

using sim::Clock;

// The bench's script: the column tilts to 45 degrees half-way and U goes to 3 m/s 0.1 s later
// (wall seconds after the bed began running).
constexpr double kAngle = 45, kVelocity = 3;

// The simulation thread alone, from the poured cloud, with the UI's runner options: the same
// script at the same wall times, the status read as often as the UI reads it. Measured over the
// same window as the UI row (after its first full second of running).
UiRunStats runner_alone(const sim::Case& c, double seconds) {
  RunnerOptions options;
  options.settle = false;
  Runner runner(c, options);
  UiRunStats st;
  Clock::time_point running_since{}, window_start{};
  bool running = false, window = false, tilted = false, faster = false;
  double sim0 = 0;
  RunnerStatus status;
  for (;;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    status = runner.status();
    if (status.phase == Phase::failed) throw std::runtime_error(status.error);
    if (!running && status.phase == Phase::running) {
      running = true;
      running_since = Clock::now();
    }
    if (!running) continue;
    const double t = sim::seconds_since(running_since);
    if (!window && t >= 1.0) {
      window = true;
      window_start = Clock::now();
      sim0 = status.run_time;
    }
    if (!tilted && t >= 0.5 * seconds) {
      runner.send({Command::Kind::set_angle, kAngle, {}, {}, {}});
      tilted = true;
    }
    if (!faster && t >= 0.5 * seconds + 0.1) {
      runner.send({Command::Kind::set_inlet_velocity, kVelocity, {}, {}, {}});
      faster = true;
    }
    if (t > seconds) break;
  }
  st.seconds = sim::seconds_since(window_start);
  st.sim_speed = (status.run_time - sim0) / st.seconds;
  st.particle_steps_per_second = status.particle_steps_per_second;
  st.particles = status.particles;
  runner.stop();
  return st;
}

}  // namespace

int bench_ui(const std::vector<sim::Case>& cases, double seconds, bool json) {
  nlohmann::json rows = nlohmann::json::array();
  if (!json)
    std::printf(
        "# bench ui: offscreen UI (ImGui OpenGL3 on an EGL pbuffer, 1280x720) + view "
        "(EGL) + simulation, %.0f s of running each, from the poured cloud; the script "
        "tilts to %.0f deg and sets U = %.0f m/s half-way. Then the same without UI and view "
        "(the simulation thread alone)\n%-32s %9s %9s %11s %9s %12s %12s %12s %9s\n",
        seconds, kAngle, kVelocity, "case", "particles", "UI fps", "UI fps min", "view fps",
        "sim/wall", "p-steps/s", "alone", "UI cost");
  for (const sim::Case& c : cases) {
    UiOptions o;
    o.offscreen = true;
    o.width = 1280;
    o.height = 720;
    o.settle = false;
    o.max_seconds = seconds;
    char script[96];
    std::snprintf(script, sizeof script, "%.2f:angle=%g;%.2f:u=%g", 0.5 * seconds, kAngle,
                  0.5 * seconds + 0.1, kVelocity);
    o.script = script;
    UiRunStats st;
    const int rc = run_ui(c, o, &st);
    if (rc != 0) return rc;
    const UiRunStats alone = runner_alone(c, seconds);
    const double cost = 1 - st.sim_speed / alone.sim_speed;
    rows.push_back({{"case", c.source},
                    {"particles", st.particles},
                    {"ui_fps", st.ui_fps},
                    {"ui_fps_min", st.ui_fps_min},
                    {"view_fps", st.view_fps},
                    {"simulated_per_wall_second", st.sim_speed},
                    {"particle_steps_per_second", st.particle_steps_per_second},
                    {"seconds", st.seconds},
                    {"alone_simulated_per_wall_second", alone.sim_speed},
                    {"ui_cost", cost}});
    if (!json)
      std::printf("%-32s %9zu %9.1f %11.1f %9.1f %12.3f %12.3g %12.3f %8.0f%%\n",
                  c.source.substr(c.source.size() > 32 ? c.source.size() - 32 : 0).c_str(),
                  st.particles, st.ui_fps, st.ui_fps_min, st.view_fps, st.sim_speed,
                  st.particle_steps_per_second, alone.sim_speed, 100 * cost);
  }
  if (json) std::printf("%s\n", nlohmann::json({{"bench", "ui"}, {"rows", rows}}).dump(2).c_str());
  return 0;
}

}  // namespace app
