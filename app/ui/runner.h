// Runner: the simulation thread of the interactive app. It owns the sim::State; the UI thread
// sends Commands, which the runner applies between steps, in order, and reads immutable Snapshots
// from a latest-value mailbox. A lock covers a pointer swap or a queue push/pop, never a step, a
// copy or a frame.
//
// Index: Mailbox · Command · RunnerStatus · Runner
#pragma once

#include "sim/case.h"
#include "sim/snapshot.h"

#include "app/run/recording_finisher.h"

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

namespace app {

// --- Mailbox ---

// Latest-value hand-off between one producer and any number of readers: publish() replaces the
// value (values nobody read are dropped), readers share the newest one. The lock covers the
// pointer swap only; the value it replaces is released after the lock.
template <class T>
class Mailbox {
 public:
  struct Entry {
    std::shared_ptr<const T> value;  // null before the first publication
    std::uint64_t version = 0;       // publications up to and including this value
  };

  void publish(std::shared_ptr<const T> value) {
    {
      std::lock_guard lock(mutex_);
      value_.swap(value);
      ++version_;
    }
  }  // `value` (now the old one) is released here, outside the lock
  std::shared_ptr<const T> latest() const {
    std::lock_guard lock(mutex_);
    return value_;
  }
  std::uint64_t version() const {
    std::lock_guard lock(mutex_);
    return version_;
  }
  // The value and its version, read together.
  Entry read() const {
    std::lock_guard lock(mutex_);
    return {value_, version_};
  }

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const T> value_;
  std::uint64_t version_ = 0;
};

// --- Command ---

// What the UI asks of the simulation thread; applied between two steps, in the order sent.
struct Command {
  enum class Kind {
    pause,               // stop stepping (the thread waits for the next command)
    resume,              // step again (ignored after a failure: reset first)
    step_once,           // exactly one DEM step, then paused; publishes its snapshot
    reset,               // a new bed: pour, settle, gas on (reset_case, else the current case)
    set_angle,           // value: degrees from vertical, clamped to [0, 90]
    set_inlet_velocity,  // value: superficial gas velocity, m/s, clamped to [0, 100]; drops the
                         // case's inlet schedule; ignored (with a note) when gas.model = none
    set_inlet_schedule,  // schedule: U(t) piecewise linear, t in run time (RunnerStatus::run_time),
                         // U clamped as above; the simulation follows it step by step (a ramp is
                         // two points); ignored (with a note) when gas.model = none or invalid
    start_recording,     // path: folder for frames/ and vtk/ at the case's output cadence
    stop_recording,      // finish the files (and movie.mp4 if frames were written), off the
                         // simulation thread: see RunnerStatus::recordings_finishing
    save_snapshot,       // path: PATH.vtu or .vtp (+ PATH.vti with the gas) of the current state
    set_view_slice,      // value: x through the depth, m (< 0: the depth average): the void map,
                         // bubbles and gas files of a 3-D gas show its slice of cells from now on
                         // (as output.slice_x); ignored (with a note) for a depth-averaged gas
  };
  Kind kind = Kind::pause;
  double value = 0;
  std::filesystem::path path;
  std::optional<sim::Case> reset_case;    // another bed (particle count/size presets) or none
  std::vector<sim::InletPoint> schedule;  // set_inlet_schedule's U(t)
};

std::string_view name_of(Command::Kind kind);

// --- RunnerStatus ---

enum class Phase {
  starting,  // making the state, pouring
  settling,  // the poured bed falls and comes to rest (no gas yet)
  running,
  paused,
  stopped,  // stop() was called; the thread has ended
  failed,   // a blow-up (or a bed that could not be made): no more steps until a reset
};

std::string_view name_of(Phase phase);

struct RunnerStatus {
  Phase phase = Phase::starting;
  double run_time = 0;        // simulated s since the run began (the gas went on), s
  double time = 0;            // simulated s since pouring (as Snapshot::time), s
  std::int64_t step = 0;      // DEM steps since pouring (as Snapshot::step; restarts on a reset), -
  std::size_t particles = 0;  // -
  double angle_deg = 0;       // the controls now, deg
  double inlet_velocity = 0;  // m/s
  double sim_speed = 0;       // simulated s per wall s over the last ~1 s of stepping (0: paused)
  double particle_steps_per_second = 0;  // over the same window
  bool recording = false;
  // Stopped recordings whose queued frames and movie.mp4 are still being written (on threads of
  // their own: the bed steps on meanwhile); their counts and notes arrive when they end.
  std::size_t recordings_finishing = 0;
  std::filesystem::path recording_dir;  // of the current (or last) recording
  std::size_t frames_recorded = 0;      // PNG frames written by the current (or last) recording
  std::size_t vtk_files_recorded = 0;   // .vtu/.vtp (+ .vti) files written by it
  int resets = 0;                       // resets applied
  int view_slice = -1;  // the 3-D gas's slice of cells shown (sim::GasState::view_slice), -1: mean
  std::string error;    // what made the runner fail (phase failed), e.g. a sim::BlowUpError
  std::string note;     // the last non-fatal remark: an ignored command, a recording problem
};

// --- Runner ---

struct RunnerOptions {
  // Wall seconds between published snapshots while running (at most ~60 a second by default).
  // A snapshot is also published after each step_once and after every batch of commands (while
  // running, after the step that follows it, so that Snapshot::step strictly increases).
  double publish_every_seconds = 1.0 / 60;
  bool start_paused = false;  // prepare the bed, publish it, then wait for resume / step_once
  bool settle = true;         // pour + settle before the gas goes on; false: pour only (tests)
};

class Runner {
 public:
  // Starts the simulation thread, which makes the bed (pour, settle, gas on) and then steps.
  // Stepping uses the case's numerics.threads.
  explicit Runner(sim::Case setup, RunnerOptions options = {});
  ~Runner();  // stop() + join
  Runner(const Runner&) = delete;
  Runner& operator=(const Runner&) = delete;

  // Thread-safe, FIFO; takes the queue lock for a push only (never waits for a step).
  void send(Command command);

  // The newest snapshot (null until the bed has been poured) and the count of publications.
  // Versions always increase; Snapshot::step increases too, except that it restarts on a reset.
  std::shared_ptr<const sim::Snapshot> latest() const { return snapshots_.latest(); }
  std::uint64_t snapshot_version() const { return snapshots_.version(); }
  Mailbox<sim::Snapshot>::Entry read() const { return snapshots_.read(); }

  // Published before the snapshot it describes, and after every command: once a snapshot or a
  // command in applied() is visible, status() is at least that new.
  RunnerStatus status() const;

  // Asks the thread to end and joins it. The thread checks between steps, and every 0.01 s of
  // simulated time while settling, so this returns within a step (or one settling check) plus
  // the time to finish an open recording. A recording open at the stop is checkpointed first
  // (DIR/checkpoint, with DIR/diagnostics.csv's header): `fluidbed run --resume DIR` goes on
  // from there headless, at the angle and U of the moment, for the case's time.end more.
  // Idempotent; commands still queued are dropped.
  void stop();

  // Test seam: every command the thread has taken off the queue, in order (those it ignored
  // too), with reset_case left out.
  std::vector<Command> applied() const;

 private:
  struct Loop;  // the simulation thread's own data (State, Case, recording), defined in runner.cpp

  void run();
  std::deque<Command> take_commands(bool wait);
  void apply(Command& command, bool superseded_reset);
  void rebuild(sim::Case setup);
  void advance(bool force_publish);
  void take_and_publish();
  void publish_status(const sim::State& state);
  void start_recording(const std::filesystem::path& dir);
  void stop_recording();
  void checkpoint_recording();  // the open recording's folder, resumable (see stop())
  // Takes in finished recordings' counts and notes; true if there were any.
  bool collect_recordings(const std::vector<RecordingFinisher::Outcome>& done);
  void wake();  // a recording has been finished: the thread takes it in (even while paused)
  void save_snapshot(const std::filesystem::path& path);
  void set_schedule(const std::vector<sim::InletPoint>& schedule);
  bool interrupted() const;

  RunnerOptions options_;
  std::unique_ptr<Loop> loop_;  // touched by the simulation thread only (after the constructor)

  // UI -> simulation thread
  mutable std::mutex queue_mutex_;
  std::condition_variable queue_changed_;
  std::deque<Command> queue_;
  bool stop_requested_ = false;         // under queue_mutex_ (for the wait)
  bool wake_requested_ = false;         // under queue_mutex_: see wake()
  std::atomic<bool> stop_flag_{false};  // the same, read between steps without the lock
  std::atomic<int> queued_resets_{0};   // resets in queue_: they cut short a bed being settled

  // simulation thread -> UI
  Mailbox<sim::Snapshot> snapshots_;
  Mailbox<RunnerStatus> status_;
  mutable std::mutex applied_mutex_;
  std::vector<Command> applied_;

  std::mutex join_mutex_;
  std::thread thread_;  // last: started after everything above exists
};

}  // namespace app
