// The output folder of a headless run: one run at a time (a lock file held while the run lasts),
// and never a silent deletion: a folder that holds a previous run is refused unless the run
// resumes it or --force moves the previous run's files aside into DIR/previous_run_N/.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace app {

// A problem with the output folder; exit_code: 1 (it holds a previous run: say --force or
// --resume), 4 (in use by another run, or not writable).
class RunDirectoryError : public std::runtime_error {
 public:
  RunDirectoryError(const std::string& what, int exit_code)
      : std::runtime_error(what), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

enum class DirectoryMode { fresh, force, resume };

class RunDirectory {
 public:
  // Creates `dir` if needed and takes its lock (DIR/.fluidbed.lock, flock: released when the
  // process ends, however it ends). fresh: refuses a folder holding a previous run; force: moves
  // that run's files into DIR/previous_run_N/ (user files stay); resume: keeps everything.
  RunDirectory(std::filesystem::path dir, DirectoryMode mode);
  ~RunDirectory();
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  const std::filesystem::path& path() const { return dir_; }
  // Where --force moved the previous run ("" when nothing was moved).
  const std::filesystem::path& moved_to() const { return moved_to_; }

 private:
  std::filesystem::path dir_;
  std::filesystem::path moved_to_;
  int lock_fd_ = -1;
};

// The files and folders a headless run writes into its folder (what --force moves aside).
const std::vector<std::string>& run_outputs();

// Leftovers of a run killed mid-write: temporary files (*.tmp, *.tmp.png, movie.tmp.mp4) under
// dir, removed; returns how many.
std::size_t remove_partial_files(const std::filesystem::path& dir);

}  // namespace app
