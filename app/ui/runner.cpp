#include "app/ui/runner.h"

#include "sim/clock.h"
#include "sim/gas_step.h"
#include "sim/run_start.h"
#include "sim/step.h"

#include "render/vtk_export.h"

#include "app/run/output_files.h"
#include "app/run/output_worker.h"
#include "app/run/recording_finisher.h"
#include "app/run/run_checkpoint.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>
#include <stdexcept>

namespace app {

namespace {

namespace fs = std::filesystem;
using sim::Clock;

constexpr double kDefaultFrameEvery = 0.02;  // s: frames of a recording when the case asks none
constexpr double kRateWindow = 1.0;          // wall s over which the speeds are measured

// Thrown from the settling callback to cut the bed short: stop() or a newer reset.
struct Interrupted {};

std::string number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

std::string_view name_of(Command::Kind kind) {
  switch (kind) {
    case Command::Kind::pause:
      return "pause";
    case Command::Kind::resume:
      return "resume";
    case Command::Kind::step_once:
      return "step_once";
    case Command::Kind::reset:
      return "reset";
    case Command::Kind::set_angle:
      return "set_angle";
    case Command::Kind::set_inlet_velocity:
      return "set_inlet_velocity";
    case Command::Kind::set_inlet_schedule:
      return "set_inlet_schedule";
    case Command::Kind::start_recording:
      return "start_recording";
    case Command::Kind::stop_recording:
      return "stop_recording";
    case Command::Kind::save_snapshot:
      return "save_snapshot";
    case Command::Kind::set_view_slice:
      return "set_view_slice";
  }
  return "?";
}

std::string_view name_of(Phase phase) {
  switch (phase) {
    case Phase::starting:
      return "starting";
    case Phase::settling:
      return "settling";
    case Phase::running:
      return "running";
    case Phase::paused:
      return "paused";
    case Phase::stopped:
      return "stopped";
    case Phase::failed:
      return "failed";
  }
  return "?";
}

// --- The simulation thread's own data ---

struct Runner::Loop {
  explicit Loop(std::function<void()> wake) : finisher(std::move(wake)) {}

  sim::Case setup;      // the bed now (the last reset_case, else the constructor's)
  sim::State state;     // valid for stepping when ready && !failed
  bool ready = false;   // state holds a prepared bed
  bool failed = false;  // a blow-up or a bed that could not be made; reset clears it
  bool paused = false;
  bool stopped = false;               // the thread is ending
  Phase preparing = Phase::starting;  // what !ready means: starting or settling
  double run_t0 = 0;                  // state.time when the run began (gas on), s
  std::int64_t run_step0 = 0;         // state.step then
  Clock::time_point last_publish{};
  bool publish_pending = false;  // a command was applied after the last published snapshot
  int resets = 0;
  std::string error, note;

  // Speeds over the last ~kRateWindow of stepping.
  bool window_open = false;
  Clock::time_point window_wall{};
  double window_time = 0;
  std::int64_t window_step = 0;
  double sim_speed = 0, particle_steps_per_second = 0;

  // Recording.
  std::unique_ptr<OutputWorker> recorder;
  fs::path recording_dir;
  sim::Case recording_case;  // the case with the recording's output cadence
  std::int64_t record_step0 = 0, frame_every = 0, vtk_every = 0;  // DEM steps
  std::size_t frames = 0, vtk_files = 0;
  // Stopped recordings whose last frames and movie are being written (last: its threads wake the
  // runner, so they end before the rest of the loop goes).
  RecordingFinisher finisher;
};

// --- Runner: the UI side ---

Runner::Runner(sim::Case setup, RunnerOptions options)
    : options_(options), loop_(std::make_unique<Loop>([this] { wake(); })) {
  loop_->setup = std::move(setup);
  loop_->paused = options_.start_paused;
  status_.publish(std::make_shared<const RunnerStatus>());
  thread_ = std::thread([this] { run(); });
}

Runner::~Runner() { stop(); }

void Runner::send(Command command) {
  {
    std::lock_guard lock(queue_mutex_);
    if (command.kind == Command::Kind::reset) ++queued_resets_;
    queue_.push_back(std::move(command));
  }
  queue_changed_.notify_one();
}

void Runner::wake() {
  {
    std::lock_guard lock(queue_mutex_);
    wake_requested_ = true;
  }
  queue_changed_.notify_all();
}

RunnerStatus Runner::status() const {
  const std::shared_ptr<const RunnerStatus> s = status_.latest();
  return s ? *s : RunnerStatus{};
}

void Runner::stop() {
  {
    std::lock_guard lock(queue_mutex_);
    stop_requested_ = true;
    stop_flag_ = true;
  }
  queue_changed_.notify_all();
  std::lock_guard lock(join_mutex_);
  if (thread_.joinable()) thread_.join();
}

std::vector<Command> Runner::applied() const {
  std::lock_guard lock(applied_mutex_);
  return applied_;
}

// --- Runner: the simulation thread ---

void Runner::run() {
  Loop& L = *loop_;
  try {
    rebuild(L.setup);
    while (!stop_flag_) {
      const bool idle = L.paused || L.failed || !L.ready;
      std::deque<Command> batch = take_commands(idle);
      if (stop_flag_) break;
      if (collect_recordings(L.finisher.collect()) && batch.empty()) publish_status(L.state);
      if (!batch.empty()) {
        // Of several resets in one batch only the last one is built.
        std::size_t last_reset = batch.size();
        for (std::size_t i = 0; i < batch.size(); ++i)
          if (batch[i].kind == Command::Kind::reset) last_reset = i;
        for (std::size_t i = 0; i < batch.size() && !stop_flag_; ++i)
          apply(batch[i], batch[i].kind == Command::Kind::reset && i != last_reset);
        if (stop_flag_) break;
        // Show the commands: paused, at once; running, after the next step (so that Snapshot::step
        // strictly increases while running). A failed state is not published: the last good
        // snapshot stays.
        if (!L.ready || L.failed)
          publish_status(L.state);
        else if (L.publish_pending && L.paused)
          take_and_publish();
      }
      if (L.ready && !L.failed && !L.paused) advance(L.publish_pending);
    }
  } catch (const std::exception& e) {  // not expected: stepping and output errors are caught
    L.failed = true;
    L.error = std::string("runner: ") + e.what();
  }
  if (L.recorder) {
    try {
      checkpoint_recording();
      stop_recording();
    } catch (const std::exception& e) {
      L.note = std::string("recording: ") + e.what();
    }
  }
  collect_recordings(L.finisher.wait_all());
  L.stopped = true;
  publish_status(L.state);
}

std::deque<Command> Runner::take_commands(bool wait) {
  std::deque<Command> batch;
  std::unique_lock lock(queue_mutex_);
  if (wait)
    queue_changed_.wait(lock,
                        [&] { return !queue_.empty() || stop_requested_ || wake_requested_; });
  wake_requested_ = false;
  batch.swap(queue_);
  for (const Command& c : batch)
    if (c.kind == Command::Kind::reset) --queued_resets_;
  return batch;
}

bool Runner::interrupted() const { return stop_flag_ || queued_resets_ > 0; }

void Runner::apply(Command& command, bool superseded_reset) {
  Loop& L = *loop_;
  const double v = command.value;
  using Kind = Command::Kind;
  L.publish_pending = true;  // before the command: a step_once publishes (and clears it) itself
  switch (command.kind) {
    case Kind::pause:
      L.paused = true;
      break;
    case Kind::resume:
      if (L.failed)
        L.note = "resume ignored: the run failed; reset to start again";
      else
        L.paused = false;
      break;
    case Kind::step_once:
      L.paused = true;
      if (L.ready && !L.failed)
        advance(true);
      else
        L.note = "step_once ignored: no bed to step (failed or being made)";
      break;
    case Kind::reset:
      if (superseded_reset) {
        L.note = "reset skipped: a later reset in the same batch replaces it";
      } else {
        ++L.resets;
        rebuild(command.reset_case ? std::move(*command.reset_case) : L.setup);
      }
      break;
    case Kind::set_angle:
      if (!std::isfinite(v)) {
        L.note = "set_angle ignored: not a finite angle";
      } else {
        L.state.controls.angle_deg = sim::kAngleRange.clamp(v);
        if (L.state.controls.angle_deg != v)
          L.note = "set_angle " + number(v) + " clamped to " + number(L.state.controls.angle_deg);
      }
      break;
    case Kind::set_inlet_velocity:
      if (L.setup.gas.model == sim::GasModel::none) {
        L.note = "set_inlet_velocity ignored: the case has gas.model = \"none\" (DEM only)";
      } else if (!std::isfinite(v)) {
        L.note = "set_inlet_velocity ignored: not a finite velocity";
      } else {
        L.state.controls.inlet_velocity = sim::kInletVelocityRange.clamp(v);
        L.state.inlet_schedule.clear();  // the user's U replaces the case's U(t)
        if (L.state.controls.inlet_velocity != v)
          L.note = "set_inlet_velocity " + number(v) + " clamped to " +
                   number(L.state.controls.inlet_velocity);
      }
      break;
    case Kind::set_inlet_schedule:
      set_schedule(command.schedule);
      break;
    case Kind::start_recording:
      start_recording(command.path);
      break;
    case Kind::stop_recording:
      stop_recording();
      break;
    case Kind::save_snapshot:
      save_snapshot(command.path);
      break;
    case Kind::set_view_slice:
      if (!std::isfinite(v))
        L.note = "set_view_slice ignored: not a finite position";
      else if (!sim::set_view_slice(L.state.gas, v))
        L.note =
            "set_view_slice ignored: the gas has one cell through the depth (gas.cells = "
            "[ny, nz])";
      break;
  }
  publish_status(L.state);  // before the log: a command in applied() shows in status()
  Command logged{command.kind, command.value, command.path, std::nullopt, command.schedule};
  std::lock_guard lock(applied_mutex_);
  applied_.push_back(std::move(logged));
}

// Pour, settle (unless options_.settle is false), tracers, gas on. The old state stays in place
// until the new one is ready; a bed that cannot be made leaves the runner failed.
void Runner::rebuild(sim::Case setup) {
  Loop& L = *loop_;
  if (L.recorder) {
    stop_recording();
    L.note = "recording stopped by the reset";
  }
  L.ready = false;
  L.failed = false;
  L.error.clear();
  L.preparing = Phase::starting;
  L.window_open = false;
  publish_status(L.state);
  try {
    sim::RunStartOptions start;
    start.settle = options_.settle;
    start.on_poured = [&](const sim::State& st) {
      L.preparing = Phase::settling;
      publish_status(st);
    };
    start.on_progress = [&](const sim::State& st) {
      if (interrupted()) throw Interrupted{};
      if (sim::seconds_since(L.last_publish) >= options_.publish_every_seconds) {
        auto snapshot = sim::take_snapshot(st);
        publish_status(st);
        snapshots_.publish(std::move(snapshot));
        L.last_publish = Clock::now();
      }
    };
    L.state = sim::start_run(setup, start).state;
    L.setup = std::move(setup);
    L.run_t0 = L.state.time;
    L.run_step0 = L.state.step;
    L.ready = true;
    take_and_publish();
  } catch (const Interrupted&) {  // stop(), or a newer reset waiting in the queue
  } catch (const std::exception& e) {
    L.failed = true;
    L.error = std::string("could not make the bed: ") + e.what();
    publish_status(L.state);
  }
}

// One DEM step; then the recording's output times and the snapshot when due (or forced).
void Runner::advance(bool force_publish) {
  Loop& L = *loop_;
  try {
    sim::step(L.state);
  } catch (const std::exception& e) {  // sim::BlowUpError; the state is not published
    L.failed = true;
    L.error = e.what();
    publish_status(L.state);
    return;
  }
  std::shared_ptr<const sim::Snapshot> snapshot;
  if (L.recorder) {
    const std::int64_t k = L.state.step - L.record_step0;
    const bool frame = L.frame_every > 0 && k % L.frame_every == 0;
    const bool vtk = L.vtk_every > 0 && k % L.vtk_every == 0;
    if (frame || vtk) {
      snapshot = sim::take_snapshot(L.state);
      try {
        L.recorder->push(snapshot, frame, vtk);  // waits while the writer is 4 behind
      } catch (const std::exception& e) {
        stop_recording();  // may set a note of its own: this one says more
        L.note = std::string("recording stopped: ") + e.what();
      }
    }
  }
  if (force_publish || sim::seconds_since(L.last_publish) >= options_.publish_every_seconds) {
    if (!snapshot) snapshot = sim::take_snapshot(L.state);
    L.publish_pending = false;
    publish_status(L.state);
    snapshots_.publish(std::move(snapshot));
    L.last_publish = Clock::now();
  }
}

void Runner::take_and_publish() {
  Loop& L = *loop_;
  auto snapshot = sim::take_snapshot(L.state);
  L.publish_pending = false;
  publish_status(L.state);
  snapshots_.publish(std::move(snapshot));
  L.last_publish = Clock::now();
}

void Runner::publish_status(const sim::State& state) {
  Loop& L = *loop_;
  auto s = std::make_shared<RunnerStatus>();
  if (L.stopped)
    s->phase = Phase::stopped;
  else if (L.failed)
    s->phase = Phase::failed;
  else if (!L.ready)
    s->phase = L.preparing;
  else
    s->phase = L.paused ? Phase::paused : Phase::running;
  const bool stepping = s->phase == Phase::running || s->phase == Phase::settling;
  if (!stepping) {
    L.window_open = false;
    L.sim_speed = L.particle_steps_per_second = 0;
  } else if (!L.window_open || state.step < L.window_step) {
    L.window_open = true;
    L.window_wall = Clock::now();
    L.window_time = state.time;
    L.window_step = state.step;
  } else if (const double wall = sim::seconds_since(L.window_wall); wall >= kRateWindow) {
    L.sim_speed = (state.time - L.window_time) / wall;
    L.particle_steps_per_second = static_cast<double>(state.particles.size()) *
                                  static_cast<double>(state.step - L.window_step) / wall;
    L.window_wall = Clock::now();
    L.window_time = state.time;
    L.window_step = state.step;
  }
  s->run_time = L.ready ? state.time - L.run_t0 : 0;
  s->time = state.time;
  s->step = state.step;
  s->particles = state.particles.size();
  s->angle_deg = state.controls.angle_deg;
  s->inlet_velocity = state.controls.inlet_velocity;
  s->sim_speed = L.sim_speed;
  s->particle_steps_per_second = L.particle_steps_per_second;
  if (L.recorder) {
    const OutputStats st = L.recorder->stats();
    L.frames = st.frames;
    L.vtk_files = st.vtk_files;
  }
  s->recording = L.recorder != nullptr;
  s->recordings_finishing = L.finisher.pending();
  s->recording_dir = L.recording_dir;
  s->frames_recorded = L.frames;
  s->vtk_files_recorded = L.vtk_files;
  s->resets = L.resets;
  s->view_slice = state.gas.view_slice;
  s->error = L.error;
  s->note = L.note;
  status_.publish(std::move(s));
}

// --- Recording and saving ---

void Runner::start_recording(const fs::path& dir) {
  Loop& L = *loop_;
  if (L.recorder) {
    L.note = "start_recording ignored: already recording to " + L.recording_dir.string();
    return;
  }
  if (!L.ready || L.failed) {
    L.note = "start_recording ignored: no bed to record (failed or being made)";
    return;
  }
  sim::Case plan_case = L.setup;
  sim::OutputConfig& out = plan_case.output;
  if (out.frame_every <= 0 && out.vtk_every <= 0) out.frame_every = kDefaultFrameEvery;
  try {
    const OutputPlan plan = output_plan(plan_case, dir);
    // An earlier recording to the same folder must be finished before its files are cleared.
    collect_recordings(L.finisher.wait(dir));
    // A previous recording's frames would end up in this one's movie.
    if (!plan.frames_dir.empty()) fs::remove_all(plan.frames_dir);
    if (!plan.vtk_dir.empty()) fs::remove_all(plan.vtk_dir);
    fs::create_directories(dir);
    L.recorder = std::make_unique<OutputWorker>(plan);
    L.recording_dir = dir;
    L.recording_case = plan_case;
    L.record_step0 = L.state.step;
    L.frame_every = output_steps(out.frame_every, L.state.dt);
    L.vtk_every = output_steps(out.vtk_every, L.state.dt);
    L.frames = L.vtk_files = 0;
    L.recorder->push(sim::take_snapshot(L.state), L.frame_every > 0, L.vtk_every > 0);
  } catch (const std::exception& e) {
    L.recorder.reset();  // finishes its thread; its error was reported by push
    L.note = "start_recording to " + dir.string() + " failed: " + e.what();
  }
}

void Runner::stop_recording() {
  Loop& L = *loop_;
  if (!L.recorder) {
    L.note = "stop_recording ignored: not recording";
    return;
  }
  const OutputStats st = L.recorder->stats();  // so far; the finisher reports the final counts
  L.frames = st.frames;
  L.vtk_files = st.vtk_files;
  L.finisher.finish(std::move(L.recorder), L.recording_dir,
                    L.setup.output.movie ? L.setup.output.movie_fps : 0);
}

void Runner::checkpoint_recording() {
  Loop& L = *loop_;
  if (!L.recorder || !L.ready || L.failed) return;  // a blown-up state cannot go on
  try {
    L.recorder->drain();  // the frames so far on disk: the resumed run numbers on from them
    const OutputStats st = L.recorder->stats();
    sim::Case c = L.recording_case;
    c.column.angle_deg = L.state.controls.angle_deg;
    if (L.state.inlet_schedule.empty()) {
      c.inlet.schedule.clear();
      c.inlet.velocity = L.state.controls.inlet_velocity;
    }
    c.time.end = (L.state.time - L.run_t0) + L.setup.time.end;
    const std::string header = run_csv_header();
    write_file_atomic(L.recording_dir / "diagnostics.csv", header);
    RunCheckpoint records;
    records.run_step = L.state.step - L.run_step0;
    records.csv_bytes = header.size();
    records.frames = st.frames;
    records.vtk = st.vtk_files;
    records.run_id = new_run_id();
    write_run_checkpoint(L.recording_dir, c, L.state, records);
    L.note = "checkpointed the recording: fluidbed run --resume " + L.recording_dir.string() +
             " goes on from here";
  } catch (const std::exception& e) {
    L.note = "the recording could not be checkpointed: " + std::string(e.what());
  }
}

bool Runner::collect_recordings(const std::vector<RecordingFinisher::Outcome>& done) {
  Loop& L = *loop_;
  for (const RecordingFinisher::Outcome& o : done) {
    if (!L.recorder && o.dir == L.recording_dir) {  // the last recording: its final counts
      L.frames = o.stats.frames;
      L.vtk_files = o.stats.vtk_files;
    }
    if (!o.note.empty()) L.note = o.note;
  }
  return !done.empty();
}

// PATH.vtu (or .vtp, output.particle_format) and, with the gas on, PATH.vti: the current state,
// or after a failure the last good snapshot (the one on screen).
void Runner::set_schedule(const std::vector<sim::InletPoint>& schedule) {
  Loop& L = *loop_;
  if (L.setup.gas.model == sim::GasModel::none) {
    L.note = "set_inlet_schedule ignored: the case has gas.model = \"none\" (DEM only)";
    return;
  }
  if (!L.ready || !L.state.gas_on) {
    L.note = "set_inlet_schedule ignored: no running bed (being made, or failed)";
    return;
  }
  // Run time (from L.run_t0) to the inlet's time (from the gas going on).
  const double shift = L.run_t0 - L.state.gas_time0;
  std::vector<sim::InletPoint> points;
  for (const sim::InletPoint& p : schedule) {
    if (!std::isfinite(p.t) || !std::isfinite(p.u) ||
        (!points.empty() && p.t + shift < points.back().t)) {
      L.note = "set_inlet_schedule ignored: times must be finite and non-decreasing";
      return;
    }
    points.push_back({p.t + shift, sim::kInletVelocityRange.clamp(p.u)});
  }
  if (points.empty()) {
    L.note = "set_inlet_schedule ignored: no points";
    return;
  }
  L.state.inlet_schedule = std::move(points);
  L.state.controls.inlet_velocity =
      sim::scheduled_velocity(L.state.inlet_schedule, L.state.time - L.state.gas_time0);
}

void Runner::save_snapshot(const fs::path& path) {
  Loop& L = *loop_;
  std::shared_ptr<const sim::Snapshot> s;
  if (L.ready && !L.failed)
    s = sim::take_snapshot(L.state);
  else
    s = snapshots_.latest();
  if (!s) {
    L.note = "save_snapshot ignored: nothing to save yet";
    return;
  }
  try {
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    const render::ExportOptions o = export_options(L.setup.output);
    fs::path particles = path, vti = path;
    render::write_particles(
        *s, particles.replace_extension(render::particle_extension(o.particles)), o);
    if (!s->gas.empty()) render::write_gas_vti(*s, vti.replace_extension(".vti"), o);
  } catch (const std::exception& e) {
    L.note = "save_snapshot to " + path.string() + " failed: " + e.what();
  }
}

}  // namespace app
