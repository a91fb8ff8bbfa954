#include "app/run/recording_finisher.h"

#include <exception>
#include <utility>

namespace app {

RecordingFinisher::RecordingFinisher(std::function<void()> on_done)
    : on_done_(std::move(on_done)) {}

RecordingFinisher::~RecordingFinisher() { wait_all(); }

void RecordingFinisher::finish(std::unique_ptr<OutputWorker> recorder, std::filesystem::path dir,
                               int movie_fps) {
  std::lock_guard lock(mutex_);
  Job& job = jobs_.emplace_back();
  job.dir = std::move(dir);
  job.thread = std::thread([this, &job, rec = std::move(recorder), movie_fps]() mutable {
    Outcome& out = job.outcome;
    out.dir = job.dir;
    try {
      rec->finish();  // writes what is queued
    } catch (const std::exception& e) {
      out.note = std::string("recording: ") + e.what();
    }
    out.stats = rec->stats();
    const std::filesystem::path frames_dir = rec->plan().frames_dir;
    rec.reset();
    if (out.stats.frames > 0 && movie_fps > 0) {
      const std::string problem = make_movie(frames_dir, job.dir / "movie.mp4", movie_fps);
      if (!problem.empty()) out.note = "movie: " + problem;
    }
    job.done = true;
    if (on_done_) on_done_();
  });
}

std::vector<RecordingFinisher::Outcome> RecordingFinisher::take(
    const std::function<bool(const Job&)>& wait_for) {
  std::vector<Outcome> out;
  std::lock_guard lock(mutex_);
  for (auto it = jobs_.begin(); it != jobs_.end();) {
    if (!it->done && !wait_for(*it)) {
      ++it;
      continue;
    }
    it->thread.join();
    out.push_back(std::move(it->outcome));
    it = jobs_.erase(it);
  }
  return out;
}

std::vector<RecordingFinisher::Outcome> RecordingFinisher::collect() {
  return take([](const Job&) { return false; });
}

std::vector<RecordingFinisher::Outcome> RecordingFinisher::wait(const std::filesystem::path& dir) {
  return take([&dir](const Job& j) { return j.dir == dir; });
}

std::vector<RecordingFinisher::Outcome> RecordingFinisher::wait_all() {
  return take([](const Job&) { return true; });
}

std::size_t RecordingFinisher::pending() const {
  std::lock_guard lock(mutex_);
  return jobs_.size();
}

}  // namespace app
