// The output folder of a headless run (see run_directory.h).
#include "app/run/run_directory.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <regex>
#include <string>
#include <sys/file.h>
#include <unistd.h>

namespace app {

namespace fs = std::filesystem;

const std::vector<std::string>& run_outputs() {
  static const std::vector<std::string> names = {"summary.json",
                                                 "diagnostics.csv",
                                                 "particles_settled.csv",
                                                 "particles_final.csv",
                                                 "particles_last_good.csv",
                                                 "gas_final.csv",
                                                 "bubbles.csv",
                                                 "frames",
                                                 "vtk",
                                                 "movie.mp4",
                                                 "movie.ffmpeg.log",
                                                 "checkpoint"};
  return names;
}

namespace {

bool holds_a_run(const fs::path& dir) {
  std::error_code error;
  for (const std::string& name : run_outputs())
    if (fs::exists(dir / name, error)) return true;
  return false;
}

fs::path move_aside(const fs::path& dir) {
  fs::path target;
  for (int n = 1;; ++n) {
    target = dir / ("previous_run_" + std::to_string(n));
    std::error_code error;
    if (!fs::exists(target, error)) break;
  }
  fs::create_directories(target);
  for (const std::string& name : run_outputs()) {
    std::error_code error;
    if (fs::exists(dir / name, error)) fs::rename(dir / name, target / name);
  }
  return target;
}

}  // namespace

RunDirectory::RunDirectory(fs::path dir, DirectoryMode mode) : dir_(std::move(dir)) {
  std::error_code error;
  fs::create_directories(dir_, error);
  if (error)
    throw RunDirectoryError(
        dir_.string() + ": cannot create the output folder (" + error.message() + ")", 4);
  const fs::path lock = dir_ / ".fluidbed.lock";
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0)
    throw RunDirectoryError(
        lock.string() + ": cannot write in the output folder (" + std::strerror(errno) + ")", 4);
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t got = ::pread(lock_fd_, pid, sizeof pid - 1, 0);
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw RunDirectoryError(
        dir_.string() + ": another fluidbed run is writing here" +
            (got > 0 ? " (pid " + std::string(pid, static_cast<std::size_t>(got)) + ")"
                     : std::string()) +
            "; wait for it to end or choose another --out",
        4);
  }
  const std::string me = std::to_string(::getpid());
  if (::ftruncate(lock_fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t wrote = ::pwrite(lock_fd_, me.data(), me.size(), 0);
  }
  if (mode == DirectoryMode::fresh && holds_a_run(dir_)) {
    throw RunDirectoryError(
        dir_.string() +
            " holds a previous run (summary.json, diagnostics.csv, frames/ "
            "...); add --resume to continue it, --force to move it aside into " +
            dir_.string() + "/previous_run_N/, or choose another --out",
        1);
  }
  if (mode == DirectoryMode::force && holds_a_run(dir_)) moved_to_ = move_aside(dir_);
}

RunDirectory::~RunDirectory() {
  if (lock_fd_ >= 0) {
    std::error_code error;
    fs::remove(dir_ / ".fluidbed.lock", error);
    ::close(lock_fd_);
  }
}

bool is_partial_file(const std::string& sub, const std::string& name) {
  if (sub != "" && sub != "frames" && sub != "vtk" && sub != "checkpoint") return false;
  static const std::regex temporary(
      R"(^[A-Za-z0-9_.-]+\.(json|csv|fbck|vtp|vti|vtu|pvd|py|png|txt)\.tmp(\.png)?$)");
  static const std::regex movie(R"(^[A-Za-z0-9_-]+\.tmp\.mp4$)");
  return std::regex_match(name, temporary) || (sub.empty() && std::regex_match(name, movie));
}

std::size_t remove_partial_files(const fs::path& dir) {
  std::size_t removed = 0;
  for (const std::string sub : {"", "frames", "vtk", "checkpoint"}) {
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(sub.empty() ? dir : dir / sub, error)) {
      std::error_code status_error;
      if (!entry.is_regular_file(status_error) || entry.is_symlink(status_error)) continue;
      if (!is_partial_file(sub, entry.path().filename().string())) continue;
      if (fs::remove(entry.path(), status_error)) ++removed;
    }
  }
  return removed;
}

}  // namespace app
