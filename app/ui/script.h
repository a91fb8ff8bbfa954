// The UI's scripted actions: --script "T:action[=value];..." and lesson files (one action a line),
// parsed into Actions that the UI runs at their times, and the U ramp a script can start.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace app {

struct Action {
  double at = 0;           // wall s after the bed started running, or (simulated) s of run time
  bool simulated = false;  // "@T:": at T s of simulated run time (independent of the speed)
  std::string name, value;
};

// The action names a script or lesson may use.
const std::vector<std::string>& known_actions();

// One "T:action[=value]" item; `where` names its source in messages ("--script", "FILE:LINE").
// Throws std::invalid_argument naming the item and the fix.
Action parse_action(const std::string& item, const std::string& where);

// --script's text: items separated by ';', in the order written.
std::vector<Action> parse_script(const std::string& text);

// A lesson file: one action a line ('#' starts a comment line; a say text may hold ';').
std::vector<Action> parse_lesson(const std::filesystem::path& path);

}  // namespace app
