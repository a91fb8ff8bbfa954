// RecordingFinisher: ends recordings off the simulation thread. Stopping a recording means writing
// the frames still queued and then running ffmpeg over them (about a second per 100 frames here);
// on the simulation thread that froze the live bed. Each recording handed over here is finished on
// a thread of its own; the runner collects the outcomes between steps.
#pragma once

#include "app/run/output_worker.h"

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace app {

class RecordingFinisher {
 public:
  struct Outcome {
    std::filesystem::path dir;  // the recording's folder
    OutputStats stats;          // of the whole recording
    std::string note;           // "" or what went wrong ("recording: ...", "movie: ...")
  };

  // on_done runs on a finishing thread each time a recording has been finished (to wake the
  // simulation thread); it must not call back into this object.
  explicit RecordingFinisher(std::function<void()> on_done);
  ~RecordingFinisher();  // waits for every recording (their outcomes are dropped)
  RecordingFinisher(const RecordingFinisher&) = delete;
  RecordingFinisher& operator=(const RecordingFinisher&) = delete;

  // Takes over a recording to dir: writes what is queued, then, when movie_fps > 0 and frames
  // were written, DIR/movie.mp4 at that frame rate.
  void finish(std::unique_ptr<OutputWorker> recorder, std::filesystem::path dir, int movie_fps);
  // The recordings finished since the last call, in the order they were handed over.
  std::vector<Outcome> collect();
  // Waits for the recordings to dir (none: returns at once), then collects like collect().
  std::vector<Outcome> wait(const std::filesystem::path& dir);
  // Waits for every recording, then collects.
  std::vector<Outcome> wait_all();
  // Recordings handed over and not yet collected.
  std::size_t pending() const;

 private:
  struct Job {
    std::filesystem::path dir;
    std::thread thread;
    std::atomic<bool> done{false};
    Outcome outcome;  // written by the job's thread before done, read after
  };
  std::vector<Outcome> take(const std::function<bool(const Job&)>& wait_for);

  std::function<void()> on_done_;
  mutable std::mutex mutex_;  // guards jobs_ (the list, not a job's outcome)
  std::list<Job> jobs_;
};

}  // namespace app
