#include "app/ui/script.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace app {

const std::vector<std::string>& known_actions() {
  static const std::vector<std::string> known = {
      "angle", "u",      "ramp",       "say",      "pause", "resume",     "step",
      "reset", "record", "stoprecord", "snapshot", "slice", "screenshot", "quit"};
  return known;
}

// One "T:action[=value]" item; `where` names its source in messages.
Action parse_action(const std::string& item, const std::string& where) {
  const auto colon = item.find(':');
  Action a;
  try {
    if (colon == std::string::npos) throw std::invalid_argument("no ':'");
    std::string when = item.substr(0, colon);
    when.erase(0, when.find_first_not_of(" \t"));
    a.simulated = !when.empty() && when[0] == '@';
    a.at = std::stod(a.simulated ? when.substr(1) : when);
  } catch (const std::exception&) {
    throw std::invalid_argument(where + ": '" + item +
                                "' must be T:action[=value], T in wall seconds or @T in "
                                "simulated seconds (e.g. 2:angle=30, @0.5:quit)");
  }
  std::string rest = item.substr(colon + 1);
  rest.erase(0, rest.find_first_not_of(" \t"));
  const auto eq = rest.find('=');
  a.name = rest.substr(0, eq);
  a.name.erase(a.name.find_last_not_of(" \t") + 1);
  a.value = eq == std::string::npos ? "" : rest.substr(eq + 1);
  const auto& known = known_actions();
  if (std::find(known.begin(), known.end(), a.name) == known.end()) {
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    throw std::invalid_argument(where + ": unknown action '" + a.name + "' (known: " + list + ")");
  }
  if (a.name == "ramp") {
    double u0 = 0, u1 = 0, t = 0;
    char tail = 0;
    if (std::sscanf(a.value.c_str(), "%lf,%lf,%lf%c", &u0, &u1, &t, &tail) != 3 || !(t > 0) ||
        !(u0 >= 0) || !(u1 >= 0))
      throw std::invalid_argument(where + ": '" + item +
                                  "': ramp=U0,U1,SECONDS (m/s, m/s, simulated s > 0)");
  }
  if (a.name == "slice" && a.value != "mean") {
    std::size_t used = 0;
    double x = -1;
    try {
      x = std::stod(a.value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != a.value.size() || !(x >= 0))
      throw std::invalid_argument(where + ": '" + item +
                                  "': slice=X (m through the depth, >= 0) or slice=mean");
  }
  return a;
}

std::vector<Action> parse_script(const std::string& text) {
  std::vector<Action> actions;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ';')) {
    if (item.find_first_not_of(" \t") == std::string::npos) continue;
    actions.push_back(parse_action(item, "--script"));
  }
  return actions;  // in the order written; each waits for its time
}

// A lesson file: one action per line (a `say` text may hold ';'), '#' starts a comment line.
std::vector<Action> parse_lesson(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in)
    throw std::invalid_argument("--lesson " + path.string() +
                                ": cannot read it (give a lesson file, e.g. "
                                "assets/lessons/fluidization.lesson)");
  std::vector<Action> actions;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    line.erase(line.find_last_not_of(" \t\r") + 1);
    actions.push_back(parse_action(line, path.string() + ":" + std::to_string(number)));
  }
  return actions;
}

}  // namespace app
