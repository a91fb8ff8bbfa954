// `fluidbed ui [CASE]`: the interactive application. Three threads:
//   - the simulation (app::Runner) steps the bed and publishes snapshots;
//   - the view renderer owns a headless EGL context and a render::Scene, draws the newest
//     snapshot and publishes RGBA frames (latest-value mailboxes both ways);
//   - the UI thread (GLFW window, GL 3.3 core, Dear ImGui) only uploads the newest frame as a
//     texture, draws the panels and sends commands.
#pragma once

#include "sim/case.h"

#include <filesystem>
#include <string>

namespace app {

struct UiOptions {
  // Scripted actions, "T:action[=value];..." with T in wall seconds after the bed started running:
  // angle=DEG, u=M/S, pause, resume, step, reset, record=DIR, stoprecord, snapshot=PATH,
  // screenshot=PNG (also writes PNG.json with the time, controls and mean particle position),
  // quit. For demos and the smoke test.
  std::string script;
  int width = 1600, height = 900;  // window, pixels
  bool settle = true;              // pour + settle first (false: start from the poured cloud)
};

// Returns the exit code: 0 closed, 2 no display (the message names xvfb-run and the headless
// commands) or a bad script.
int run_ui(const sim::Case& setup, const UiOptions& options);

}  // namespace app
