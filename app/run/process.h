// Child processes without a shell: a program and its arguments as a vector, so that nothing in an
// argument (spaces, quotes, `$(...)`, `;`) is interpreted.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace app {

// Runs argv[0] (looked up on PATH unless it holds a '/') with the arguments argv[1...], its stdin
// from /dev/null and its stdout and stderr into `log` (made or truncated; empty: /dev/null), and
// waits for it. Returns its exit status (0: success), 128 + the signal that ended it, or 127 when
// it could not be started (not found, not executable, the log could not be opened).
int run_process(const std::vector<std::string>& argv, const std::filesystem::path& log = {});

// The executable `name` would start as on PATH (as `command -v`); empty when there is none.
std::filesystem::path find_program(const std::string& name);

// argv as one shell-quoted line, for messages only (never run).
std::string command_line(const std::vector<std::string>& argv);

}  // namespace app
