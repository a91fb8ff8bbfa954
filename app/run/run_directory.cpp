// The output folder of a headless run (see run_directory.h).
#include "app/run/run_directory.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <string_view>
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

const std::vector<std::string>& study_outputs() {
  static const std::vector<std::string> names = {"report.md",      "results.json", "presets.toml",
                                                 "stability.json", "stability.md", "units",
                                                 "ladders",        "*.png"};
  return names;
}

namespace {

// The entries of dir that `outputs` names (a name, or "*.EXT": every file with that extension).
std::vector<fs::path> present(const fs::path& dir, const std::vector<std::string>& outputs) {
  std::vector<fs::path> found;
  std::error_code error;
  for (const std::string& name : outputs) {
    if (name.rfind("*.", 0) == 0) {
      const std::string extension = name.substr(1);
      for (const auto& entry : fs::directory_iterator(dir, error))
        if (entry.path().extension() == extension && entry.is_regular_file(error))
          found.push_back(entry.path());
    } else if (fs::exists(dir / name, error)) {
      found.push_back(dir / name);
    }
  }
  return found;
}

fs::path move_aside(const fs::path& dir, const std::vector<std::string>& outputs) {
  fs::path target;
  for (int n = 1;; ++n) {
    target = dir / ("previous_run_" + std::to_string(n));
    std::error_code error;
    if (!fs::exists(target, error)) break;
  }
  fs::create_directories(target);
  for (const fs::path& p : present(dir, outputs)) fs::rename(p, target / p.filename());
  return target;
}

// Folders no run may write into or move files out of: the root, the home folder, the system's.
void refuse_system_folder(const fs::path& dir) {
  std::error_code error;
  const fs::path here = fs::weakly_canonical(fs::absolute(dir, error), error);
  std::vector<fs::path> refused = {"/",     "/bin",  "/boot", "/dev", "/etc", "/lib",
                                   "/proc", "/root", "/sbin", "/sys", "/usr", "/var"};
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    refused.push_back(fs::weakly_canonical(home, error));
  for (const fs::path& r : refused)
    if (here == r)
      throw RunDirectoryError(
          dir.string() + " is " +
              (r == "/" ? std::string("the root folder")
                        : "a folder of the system or the home folder (" + r.string() + ")") +
              "; give a run a folder of its own, e.g. --out " +
              (r == "/" ? std::string("/tmp") : r.string()) + "/fluidbed_run",
          1);
}

}  // namespace

RunDirectory::RunDirectory(fs::path dir, DirectoryMode mode, FolderOf of) : dir_(std::move(dir)) {
  const bool study = of == FolderOf::study;
  const std::vector<std::string>& outputs = study ? study_outputs() : run_outputs();
  refuse_system_folder(dir_);
  std::error_code error;
  const bool existed = fs::exists(dir_, error);
  if (mode == DirectoryMode::resume && !existed)
    throw RunDirectoryError(dir_.string() +
                                ": no such folder to resume; give the folder of the "
                                "run to continue, or start a new run without --resume",
                            1);
  fs::create_directories(dir_, error);
  if (error)
    throw RunDirectoryError(
        dir_.string() + ": cannot create the output folder (" + error.message() + ")", 4);
  // A refused start leaves nothing behind: no lock file, and no folder it created.
  const auto give_up = [&](const std::string& why, int code) {
    std::error_code ignored;
    if (lock_fd_ >= 0) {
      fs::remove(dir_ / ".fluidbed.lock", ignored);
      ::close(lock_fd_);
      lock_fd_ = -1;
    }
    if (!existed) fs::remove(dir_, ignored);
    throw RunDirectoryError(why, code);
  };
  const fs::path lock = dir_ / ".fluidbed.lock";
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0)
    give_up(lock.string() + ": cannot write in the output folder (" + std::strerror(errno) + ")",
            4);
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t got = ::pread(lock_fd_, pid, sizeof pid - 1, 0);
    ::close(lock_fd_);  // the lock file is the other run's: it stays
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
  const bool holds = !present(dir_, outputs).empty();
  if (mode == DirectoryMode::fresh && holds)
    give_up(dir_.string() + " holds a previous " +
                (study ? "study (report.md, results.json ...)"
                       : "run (summary.json, diagnostics.csv, frames/ ...)") +
                "; " + (study ? "" : "add --resume to continue it, ") +
                "--force to move it aside into " + dir_.string() +
                "/previous_run_N/, or choose another --out",
            1);
  if (mode == DirectoryMode::force && holds) moved_to_ = move_aside(dir_, outputs);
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
  const auto ends_with = [&](std::string_view tail) {
    return name.size() > tail.size() &&
           name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
  };
  const auto plain = [](std::string_view part) {
    return !part.empty() && std::all_of(part.begin(), part.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    });
  };
  // NAME.tmp.mp4: the movie, in the run folder itself.
  if (sub.empty() && ends_with(".tmp.mp4"))
    return plain(name.substr(0, name.size() - 8)) && name.find('.') == name.size() - 8;
  // FILE.EXT.tmp or FILE.EXT.tmp.png, EXT one FluidBed writes.
  std::string_view stem = name;
  if (ends_with(".tmp.png"))
    stem.remove_suffix(8);
  else if (ends_with(".tmp"))
    stem.remove_suffix(4);
  else
    return false;
  const std::size_t dot = stem.rfind('.');
  if (dot == std::string_view::npos || dot == 0 || !plain(stem)) return false;
  const std::string_view extension = stem.substr(dot + 1);
  for (const char* ours : {"json", "csv", "fbck", "vtp", "vti", "vtu", "pvd", "py", "png", "txt"})
    if (extension == ours) return true;
  return false;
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
