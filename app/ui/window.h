// `fluidbed ui [CASE]`: the interactive application. Three threads:
//   - the simulation (app::Runner) steps the bed and publishes snapshots;
//   - the view renderer (view_renderer.h) owns a headless EGL context and a render::Scene, draws
//     the newest snapshot and publishes RGBA frames (latest-value mailboxes both ways);
//   - the UI thread (platform.h: a GLFW window, GL 3.3 core, Dear ImGui) only uploads the newest
//     frame as a texture, draws the panels and sends commands, one frame as named stages
//     (window.cpp, Frames::run).
#pragma once

#include "sim/case.h"

#include <filesystem>
#include <string>
#include <vector>

namespace app {

struct UiOptions {
  // Scripted actions, "T:action[=value];..." in order, each at T wall seconds after the bed started
  // running, or "@T:..." at T simulated seconds of the run:
  // angle=DEG, u=M/S, pause, resume, step, reset, record=DIR, stoprecord, snapshot=PATH,
  // slice=X (a 3-D gas: the void map shows the slice of cells at X m through the depth) or
  // slice=mean (the depth average),
  // screenshot=PNG (also writes PNG.json with the time, controls and mean particle position; it
  // waits for the first view frame),
  // quit; ramp=U0,U1,T (U from U0 to U1 over T simulated s, linear, as the simulation's inlet
  // schedule; a slider or a later u= ends it); say=TEXT (a lesson's step, shown over the view). For
  // demos and the tests.
  std::string script;
  // A lesson file: the same actions, one a line ('#': a comment line; a say text may hold ';'),
  // run beside the script (e.g. assets/lessons/fluidization.lesson).
  std::filesystem::path lesson;
  int width = 1600, height = 900;  // window, pixels
  bool settle = true;              // pour + settle first (false: start from the poured cloud)
  // No window: the UI is drawn by ImGui's OpenGL3 backend into an EGL pbuffer (no X server, no
  // input but the script). For the rendered-UI test and `fluidbed bench ui`.
  bool offscreen = false;
  double max_seconds = 0;  // > 0: quit this many wall seconds after the bed started running
};

// Measured by a run of the UI (over the time the bed was running).
struct UiRunStats {
  double ui_fps = 0;      // UI frames per wall second, mean
  double ui_fps_min = 0;  // the slowest 1-s window
  double view_fps = 0;    // view frames per wall second, mean
  double sim_speed = 0;   // simulated s per wall s, mean
  double particle_steps_per_second = 0;
  double seconds = 0;  // wall s measured
  std::size_t particles = 0;
};

// Returns the exit code: 0 closed, 2 no display (the message names xvfb-run and the headless
// commands) or a bad script.
int run_ui(const sim::Case& setup, const UiOptions& options, UiRunStats* stats = nullptr);

// `fluidbed bench ui` (app/ui/bench.cpp): the offscreen UI on each case for `seconds` of running
// (the script tilts the column and changes U half-way), printing UI fps, view fps and the
// simulated/wall ratio; then the same bed and script on the simulation thread alone, and what the
// UI cost it.
int bench_ui(const std::vector<sim::Case>& cases, double seconds, bool json);

}  // namespace app
