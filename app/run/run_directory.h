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
// What the folder holds: a run's files (`fluidbed run`) or a study's report.
enum class FolderOf { run, study };

// The files and folders a headless run writes into its folder (what --force moves aside).
const std::vector<std::string>& run_outputs();
// ... and a study's (experiment, reproduce, precision, model-study); "*.png": every picture.
const std::vector<std::string>& study_outputs();

class RunDirectory {
 public:
  // Creates `dir` if needed and takes its lock (DIR/.fluidbed.lock, flock: released when the
  // process ends, however it ends). fresh: refuses a folder holding a previous run; force: moves
  // that run's files into DIR/previous_run_N/ (user files stay); resume: keeps everything.
  // `of`: whose names make the folder hold a previous one (run_outputs(), or study_outputs()).
  // Refuses the root, the home and the system's folders, and (resume) a folder that does not
  // exist; a refused start leaves no lock and no new folder.
  RunDirectory(std::filesystem::path dir, DirectoryMode mode, FolderOf of = FolderOf::run);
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

// Whether `name` is a temporary name FluidBed writes in a run folder's `sub`folder ("" the folder
// itself, or "frames", "vtk", "checkpoint"): FILE.tmp where FILE is one of its outputs (.json,
// .csv, .fbck, .vtp, .vti, .vtu, .pvd, .py, .png, .txt), FILE.tmp.png (a frame) or NAME.tmp.mp4
// (the movie). Nothing else is FluidBed's to delete: a user's notes.tmp or a.tmp.py is not.
bool is_partial_file(const std::string& sub, const std::string& name);

// Leftovers of a run killed mid-write: the files is_partial_file names in dir and its frames/,
// vtk/ and checkpoint/ folders, removed; returns how many.
std::size_t remove_partial_files(const std::filesystem::path& dir);

}  // namespace app
