// The simulation thread of the app: commands land between steps and in order; snapshots arrive in
// order; pause / step_once / resume; a prompt stop; the tilt moves the bed; a blow-up is reported
// and the last good snapshot kept; a reset rebuilds another bed; recording and saving write VTK
// files. Small beds, poured but not settled, one thread (TSan does not understand libgomp).
#include "sim/case.h"
#include "sim/checkpoint.h"
#include "sim/snapshot.h"

#include "render/vtk_export.h"

#include "app/run/headless.h"
#include "app/run/run_checkpoint.h"
#include "app/ui/runner.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace {

#if defined(__SANITIZE_THREAD__)
// VTK's XML writers run vtkSMPTools loops on TBB, which TSan cannot see into (as with libgomp):
// TBB reusing its task memory across threads reads as a race. Under TSan, VTK runs its loops
// sequentially (unless VTK_SMP_BACKEND_IN_USE is set already).
const bool kVtkSequential = setenv("VTK_SMP_BACKEND_IN_USE", "Sequential", 0) == 0;
#endif

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using app::Command;
using Kind = Command::Kind;
using app::Phase;

// tests/cases/ of the source tree (not found from __FILE__: ccache's base_dir makes it relative
// to the build folder, and the tests run in another one).
const fs::path kCases = fs::path(FLUIDBED_SOURCE_DIR) / "tests" / "cases";
// The gas on a coarse grid (dz = 1 cm in tiny's 0.2 m column).
const std::vector<std::string> kGas = {"gas.model=coupled", "gas.cells=[15,20]"};

// tests/cases/tiny.toml (500 particles, 0.15 m x 0.02 m x 0.2 m, 20 degrees) on one thread.
sim::Case tiny(std::vector<std::string> overrides = {}) {
  overrides.insert(overrides.begin(), "numerics.threads=1");
  return sim::load_case(kCases / "tiny.toml", overrides);
}
std::vector<std::string> with_gas(std::vector<std::string> overrides = {}) {
  overrides.insert(overrides.end(), kGas.begin(), kGas.end());
  return overrides;
}

app::RunnerOptions pour_only(bool start_paused = false) {
  app::RunnerOptions o;
  o.settle = false;
  o.start_paused = start_paused;
  return o;
}

Command command(Kind kind, double value = 0, fs::path path = {}) {
  Command c;
  c.kind = kind;
  c.value = value;
  c.path = std::move(path);
  return c;
}

// Polls until pred() holds; the timeout only matters when a test fails (TSan is ~10x slower and
// the machine is shared).
template <class Pred>
bool eventually(Pred pred, std::chrono::duration<double> timeout = 60s) {
  const auto t0 = Clock::now();
  while (!pred()) {
    if (Clock::now() - t0 > timeout) return pred();
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? 0 : sum / static_cast<double>(v.size());
}

class RunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fluidbed_runner_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RunnerTest, CommandsLandBetweenStepsInOrder) {
  app::Runner runner(tiny(with_gas({"column.angle_deg=0"})), pour_only());
  ASSERT_TRUE(eventually([&] { return runner.latest() != nullptr; }));
  EXPECT_EQ(runner.latest()->angle_deg, 0);
  EXPECT_EQ(runner.latest()->inlet_velocity, 0);

  // Every snapshot seen while the commands land is a state between two steps: it shows a prefix
  // of the commands (angle 0 -> 10 -> 20, U 0 -> 1.5, in the order sent), never a mix.
  std::atomic<bool> done{false};
  std::vector<std::shared_ptr<const sim::Snapshot>> seen;
  std::thread consumer([&] {
    std::uint64_t last = 0;
    while (!done) {
      const auto e = runner.read();
      if (e.version != last) seen.push_back(e.value);
      last = e.version;
      std::this_thread::sleep_for(200us);
    }
  });
  runner.send(command(Kind::set_angle, 10));
  runner.send(command(Kind::set_inlet_velocity, 1.5));
  runner.send(command(Kind::set_angle, 20));
  ASSERT_TRUE(eventually([&] { return runner.applied().size() == 3; }));
  const std::uint64_t v = runner.snapshot_version();
  ASSERT_TRUE(eventually([&] { return runner.snapshot_version() > v + 2; }));
  done = true;
  consumer.join();

  const std::vector<Command> applied = runner.applied();
  ASSERT_EQ(applied.size(), 3u);
  EXPECT_EQ(applied[0].kind, Kind::set_angle);
  EXPECT_EQ(applied[0].value, 10);
  EXPECT_EQ(applied[1].kind, Kind::set_inlet_velocity);
  EXPECT_EQ(applied[1].value, 1.5);
  EXPECT_EQ(applied[2].kind, Kind::set_angle);
  EXPECT_EQ(applied[2].value, 20);

  const auto s = runner.latest();
  EXPECT_EQ(s->angle_deg, 20);
  EXPECT_EQ(s->inlet_velocity, 1.5);
  EXPECT_FALSE(s->gas.empty());
  const app::RunnerStatus st = runner.status();
  EXPECT_EQ(st.phase, Phase::running);
  EXPECT_EQ(st.angle_deg, 20);
  EXPECT_EQ(st.inlet_velocity, 1.5);

  ASSERT_FALSE(seen.empty());
  int stage = 0;  // 0: none, 1: angle 10, 2: + U 1.5, 3: + angle 20
  for (const auto& snap : seen) {
    int now = -1;
    if (snap->angle_deg == 0 && snap->inlet_velocity == 0) now = 0;
    if (snap->angle_deg == 10 && snap->inlet_velocity == 0) now = 1;
    if (snap->angle_deg == 10 && snap->inlet_velocity == 1.5) now = 2;
    if (snap->angle_deg == 20 && snap->inlet_velocity == 1.5) now = 3;
    ASSERT_NE(now, -1) << "angle " << snap->angle_deg << ", U " << snap->inlet_velocity;
    EXPECT_GE(now, stage) << "a snapshot went back to an earlier command";
    stage = now;
  }
  EXPECT_EQ(stage, 3);
}

TEST_F(RunnerTest, ControlsAreClampedAndTheInletNeedsGas) {
  app::Runner runner(tiny(), pour_only(true));  // tiny.toml: gas.model = none
  runner.send(command(Kind::set_inlet_velocity, 1.0));
  ASSERT_TRUE(eventually([&] { return runner.applied().size() == 1; }));
  ASSERT_TRUE(
      eventually([&] { return runner.status().note.find("ignored") != std::string::npos; }));
  EXPECT_NE(runner.status().note.find("gas.model"), std::string::npos) << runner.status().note;

  runner.send(command(Kind::set_angle, 120));
  ASSERT_TRUE(eventually([&] { return runner.latest() && runner.latest()->angle_deg == 90; }));
  runner.send(command(Kind::set_angle, -5));
  ASSERT_TRUE(eventually([&] { return runner.latest()->angle_deg == 0; }));
  EXPECT_EQ(runner.latest()->inlet_velocity, 0);

  // With the gas, U is capped at the case-file limit and replaces the case's schedule.
  app::Runner gas(tiny(with_gas({"inlet.schedule=[[0.0, 0.5], [1.0, 2.0]]"})), pour_only(true));
  ASSERT_TRUE(eventually([&] { return gas.latest() != nullptr; }));
  EXPECT_EQ(gas.latest()->inlet_velocity, 0.5);
  gas.send(command(Kind::set_inlet_velocity, 250));
  gas.send(command(Kind::step_once));
  ASSERT_TRUE(eventually([&] { return gas.applied().size() == 2; }));
  ASSERT_TRUE(eventually([&] { return gas.latest()->step == 1; }));
  EXPECT_EQ(gas.latest()->inlet_velocity, 100);  // not the schedule's U(dt) = 0.5003
}

TEST_F(RunnerTest, TheViewCommandChoosesTheSliceOfA3DGasShown) {
  // A 3-D gas (2 cells through tiny's 20 mm depth): set_view_slice shows one slice's cells in the
  // snapshot's 2-D void fraction at once (paused: no step between), and x < 0 the depth average
  // again; a depth-averaged gas refuses it with a note that names gas.cells.
  app::Runner runner(tiny({"gas.model=coupled", "gas.cells=[2,15,20]"}), pour_only(true));
  ASSERT_TRUE(eventually([&] { return runner.latest() != nullptr; }));
  runner.send(command(Kind::step_once));
  ASSERT_TRUE(eventually([&] { return runner.latest()->step == 1; }));
  const auto mean = runner.latest();
  ASSERT_EQ(mean->gas3.nx, 2);
  EXPECT_EQ(runner.status().view_slice, -1);
  const std::size_t cells = mean->gas.eps.size();
  ASSERT_EQ(mean->gas3.eps.size(), 2 * cells);
  for (std::size_t c = 0; c < cells; ++c)
    ASSERT_NEAR(mean->gas.eps[c], 0.5 * (mean->gas3.eps[2 * c] + mean->gas3.eps[2 * c + 1]), 1e-15);

  runner.send(command(Kind::set_view_slice, 0.015));  // x 10-20 mm: the front slice, i = 1
  ASSERT_TRUE(eventually([&] { return runner.status().view_slice == 1; }));
  ASSERT_TRUE(eventually([&] { return runner.latest() != mean; }));  // published at once
  const auto front = runner.latest();
  EXPECT_EQ(front->step, 1);
  for (std::size_t c = 0; c < cells; ++c) ASSERT_EQ(front->gas.eps[c], front->gas3.eps[2 * c + 1]);
  EXPECT_NE(front->gas.eps, mean->gas.eps);    // 500 poured particles are not even in depth
  EXPECT_EQ(front->gas3.eps, mean->gas3.eps);  // the gas itself is untouched

  runner.send(command(Kind::set_view_slice, -1));
  ASSERT_TRUE(eventually([&] { return runner.status().view_slice == -1; }));
  ASSERT_TRUE(eventually([&] { return runner.latest() != front; }));
  EXPECT_EQ(runner.latest()->gas.eps, mean->gas.eps);

  app::Runner flat(tiny(with_gas()), pour_only(true));
  flat.send(command(Kind::set_view_slice, 0.01));
  ASSERT_TRUE(eventually([&] { return flat.applied().size() == 1; }));
  ASSERT_TRUE(eventually([&] { return flat.status().note.find("ignored") != std::string::npos; }));
  EXPECT_NE(flat.status().note.find("gas.cells"), std::string::npos) << flat.status().note;
}

TEST_F(RunnerTest, AnInletScheduleIsFollowedStepByStepInTheSimulation) {
  // A ramp from 0.5 to 2.5 m/s over 0.2 s of run time, sent while paused at run time 0: each
  // step then takes U(t) from the schedule (not the UI's frames), so after n steps U is
  // 0.5 + 10 n dt. A slider value afterwards drops the schedule. Without gas it is refused.
  app::Runner runner(tiny(with_gas()), pour_only(true));
  ASSERT_TRUE(eventually([&] { return runner.latest() != nullptr; }));
  Command ramp = command(Kind::set_inlet_schedule);
  ramp.schedule = {{0.0, 0.5}, {0.2, 2.5}};
  runner.send(ramp);
  for (int k = 0; k < 5; ++k) runner.send(command(Kind::step_once));
  ASSERT_TRUE(eventually([&] { return runner.applied().size() == 6; }));
  ASSERT_TRUE(eventually([&] { return runner.status().run_time > 0; }));
  const app::RunnerStatus st = runner.status();
  EXPECT_NEAR(st.inlet_velocity, 0.5 + 10.0 * st.run_time, 1e-9) << "run time " << st.run_time;
  EXPECT_GT(st.inlet_velocity, 0.5);
  runner.send(command(Kind::set_inlet_velocity, 1.0));
  runner.send(command(Kind::step_once));
  ASSERT_TRUE(eventually([&] { return runner.applied().size() == 8; }));
  ASSERT_TRUE(eventually([&] { return runner.status().inlet_velocity == 1.0; }));

  app::Runner dry(tiny(), pour_only(true));  // gas.model = none
  dry.send(ramp);
  ASSERT_TRUE(eventually([&] { return dry.applied().size() == 1; }));
  ASSERT_TRUE(eventually([&] { return dry.status().note.find("ignored") != std::string::npos; }));
}

TEST_F(RunnerTest, SnapshotsArriveInOrder) {
  app::Runner runner(tiny(with_gas()), pour_only());
  // A polling consumer (the UI's frame loop) while the UI also sends commands, each of which
  // makes a snapshot of its own.
  std::atomic<bool> done{false};
  std::vector<app::Mailbox<sim::Snapshot>::Entry> seen;  // the consumer's until it is joined
  std::atomic<std::size_t> count{0};
  std::thread consumer([&] {
    std::uint64_t last = 0;
    while (!done) {
      const auto e = runner.read();
      if (e.value && e.version != last) {
        seen.push_back(e);
        ++count;
      }
      last = e.version;
      std::this_thread::sleep_for(500us);
    }
  });
  ASSERT_TRUE(eventually([&] { return runner.latest() != nullptr; }));
  const auto t0 = Clock::now();
  for (int k = 0; seconds_since(t0) < 1.0 || count < 20; ++k) {
    runner.send(command(Kind::set_angle, 20 + k % 10));
    std::this_thread::sleep_for(3ms);
    ASSERT_LT(seconds_since(t0), 60);
  }
  done = true;
  consumer.join();
  ASSERT_GE(seen.size(), 20u);
  for (std::size_t i = 1; i < seen.size(); ++i) {
    EXPECT_GT(seen[i].version, seen[i - 1].version);
    EXPECT_GT(seen[i].value->step, seen[i - 1].value->step) << "at " << i;
    EXPECT_GE(seen[i].value->time, seen[i - 1].value->time);
  }
}

TEST_F(RunnerTest, PauseStopsTheStepsStepOnceTakesOneResumeGoesOn) {
  app::Runner runner(tiny(), pour_only(true));
  ASSERT_TRUE(
      eventually([&] { return runner.status().phase == Phase::paused && runner.latest(); }));
  const std::int64_t s0 = runner.latest()->step;
  const std::uint64_t v0 = runner.snapshot_version();
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(runner.latest()->step, s0);
  EXPECT_EQ(runner.snapshot_version(), v0);
  EXPECT_EQ(runner.status().step, s0);

  runner.send(command(Kind::step_once));
  ASSERT_TRUE(eventually([&] { return runner.snapshot_version() > v0; }));
  EXPECT_EQ(runner.latest()->step, s0 + 1);
  for (int k = 0; k < 3; ++k) runner.send(command(Kind::step_once));
  ASSERT_TRUE(eventually([&] { return runner.applied().size() == 4; }));
  ASSERT_TRUE(eventually([&] { return runner.latest()->step == s0 + 4; }));
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(runner.latest()->step, s0 + 4);
  EXPECT_EQ(runner.status().step, s0 + 4);
  EXPECT_EQ(runner.status().phase, Phase::paused);

  runner.send(command(Kind::resume));
  ASSERT_TRUE(eventually([&] { return runner.latest()->step > s0 + 20; }));
  EXPECT_EQ(runner.status().phase, Phase::running);

  runner.send(command(Kind::pause));
  ASSERT_TRUE(eventually([&] { return runner.status().phase == Phase::paused; }));
  // The pause publishes the state it stopped at (the status goes first, then the snapshot).
  ASSERT_TRUE(eventually([&] { return runner.latest()->step == runner.status().step; }));
  const std::int64_t p = runner.latest()->step;
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(runner.latest()->step, p);
  EXPECT_EQ(runner.status().sim_speed, 0);
}

// stop() must return within a step (or one settling check of 0.01 s simulated = 50 steps) plus
// the join. A step of this bed takes well under a millisecond in release and a few ms under TSan;
// the bound is 2 s because the test machine's two cores are shared with other builds (a thread
// may wait hundreds of ms for a core), not because stopping should take that long.
TEST_F(RunnerTest, StopIsPrompt) {
  constexpr double kBound = 2.0;  // s, wall
  {
    app::Runner runner(tiny(with_gas({"inlet.velocity=1.0"})), pour_only());
    ASSERT_TRUE(eventually([&] { return runner.latest() && runner.latest()->step > 10; }));
    const auto t0 = Clock::now();
    runner.stop();
    const double running = seconds_since(t0);
    std::printf("stop while running: %.1f ms\n", 1e3 * running);
    EXPECT_LT(running, kBound);
    EXPECT_EQ(runner.status().phase, Phase::stopped);
    runner.stop();  // idempotent
  }
  {
    app::Runner runner(tiny(), pour_only(true));
    ASSERT_TRUE(eventually([&] { return runner.status().phase == Phase::paused; }));
    const auto t0 = Clock::now();
    runner.stop();
    const double paused = seconds_since(t0);
    std::printf("stop while paused: %.1f ms\n", 1e3 * paused);
    EXPECT_LT(paused, kBound);
  }
  {
    app::RunnerOptions o;  // settle: pour, then fall for ~0.3 s simulated
    app::Runner runner(tiny(), o);
    ASSERT_TRUE(eventually([&] { return runner.status().phase == Phase::settling; }));
    const auto t0 = Clock::now();
    runner.stop();
    const double settling = seconds_since(t0);
    std::printf("stop while settling: %.1f ms\n", 1e3 * settling);
    EXPECT_LT(settling, kBound);
    EXPECT_EQ(runner.status().phase, Phase::stopped);
  }
}

// Gravity in the column frame is g0 (0, sin theta, -cos theta): tilted, the poured cloud falls
// towards the lower wall at Y = W. 500 steps (0.1 s) at 60 degrees: free sliding would move it
// 4 cm; it must move at least 5 mm (against walls, contacts and the fall along Z). Upright, it
// does not drift. Stepped with step_once, so the result does not depend on the machine's speed.
TEST_F(RunnerTest, TiltingMovesTheBedTowardsTheLowerWall) {
  auto drift = [](double angle) {
    app::Runner runner(tiny({"column.angle_deg=0"}), pour_only(true));
    EXPECT_TRUE(eventually([&] { return runner.latest() != nullptr; }));
    const auto s0 = runner.latest();
    runner.send(command(Kind::set_angle, angle));
    for (int k = 0; k < 500; ++k) runner.send(command(Kind::step_once));
    EXPECT_TRUE(eventually([&] { return runner.latest()->step == s0->step + 500; }));
    const auto s1 = runner.latest();
    EXPECT_NEAR(s1->time - s0->time, 0.1, 1e-9);
    EXPECT_EQ(s1->angle_deg, angle);
    return mean(s1->y) - mean(s0->y);
  };
  const double tilted = drift(60), upright = drift(0);
  std::printf("mean y moved %.2f mm tilted, %.2f mm upright\n", 1e3 * tilted, 1e3 * upright);
  EXPECT_GT(tilted, 5e-3);
  EXPECT_LT(std::abs(upright), 1e-3);
}

// 100 m/s through 1 cm cells at dt = 2e-4 s: a Courant number of 2 for the explicit gas
// convection (tests/cases/hard/blow_up.toml) and particles blown against the lid.
TEST_F(RunnerTest, ABlowUpFailsAndKeepsTheLastGoodSnapshot) {
  app::Runner runner(tiny(with_gas()), pour_only());
  ASSERT_TRUE(eventually([&] { return runner.latest() != nullptr; }));
  runner.send(command(Kind::set_inlet_velocity, 100));
  ASSERT_TRUE(eventually([&] { return runner.status().phase == Phase::failed; }));
  const app::RunnerStatus st = runner.status();
  EXPECT_NE(st.error.find("blow-up"), std::string::npos) << st.error;
  std::printf("%s\n", st.error.c_str());

  const auto good = runner.latest();
  const std::uint64_t v = runner.snapshot_version();
  ASSERT_TRUE(good);
  EXPECT_LE(good->step, st.step);
  for (std::size_t i = 0; i < good->size(); ++i) {
    ASSERT_TRUE(std::isfinite(good->x[i] + good->y[i] + good->z[i] + good->vx[i] + good->vy[i] +
                              good->vz[i]))
        << "particle " << i;
    ASSERT_TRUE(sim::inside(good->box, good->x[i], good->y[i], good->z[i], good->radius[i]))
        << "particle " << i;
  }
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(runner.snapshot_version(), v);  // nothing published after the failure

  runner.send(command(Kind::resume));  // refused: the state is broken
  ASSERT_TRUE(eventually([&] { return runner.applied().size() == 2; }));
  EXPECT_EQ(runner.status().phase, Phase::failed);
  EXPECT_EQ(runner.snapshot_version(), v);

  runner.send(command(Kind::reset));  // the same bed again, U back to the case's 0
  ASSERT_TRUE(eventually([&] { return runner.status().phase == Phase::running; }));
  EXPECT_TRUE(runner.status().error.empty());
  ASSERT_TRUE(eventually([&] { return runner.snapshot_version() > v; }));
  EXPECT_EQ(runner.latest()->inlet_velocity, 0);
  EXPECT_LT(runner.latest()->step, good->step);
}

TEST_F(RunnerTest, ResetWithAnotherParticleCount) {
  app::Runner runner(tiny(), pour_only());
  ASSERT_TRUE(eventually([&] { return runner.latest() != nullptr; }));
  EXPECT_EQ(runner.latest()->size(), 500u);
  Command reset = command(Kind::reset);
  reset.reset_case = tiny({"particles.count=200"});
  runner.send(reset);
  ASSERT_TRUE(eventually([&] { return runner.latest()->size() == 200u; }));
  EXPECT_EQ(runner.status().particles, 200u);
  EXPECT_EQ(runner.status().resets, 1);
  runner.send(command(Kind::set_angle, 45));
  runner.send(command(Kind::reset));  // the current bed (200), at its case angle
  ASSERT_TRUE(eventually([&] { return runner.status().resets == 2; }));
  ASSERT_TRUE(eventually([&] { return runner.applied().size() == 3; }));
  const std::uint64_t v = runner.snapshot_version();
  ASSERT_TRUE(eventually([&] { return runner.snapshot_version() > v; }));
  EXPECT_EQ(runner.latest()->size(), 200u);
  EXPECT_EQ(runner.latest()->angle_deg, 20);
  // What the UI's sliders take after a reset (app::follow_runner): the new bed's controls.
  EXPECT_EQ(runner.status().phase, Phase::running);
  EXPECT_EQ(runner.status().angle_deg, 20);
}

// VTK files only (no frames: TSan is not run over Mesa): every 10 steps from the start of the
// recording, in order, at step * dt exactly; save_snapshot writes one .vtu/.vti pair.
TEST_F(RunnerTest, RecordingAndSavingWriteVtkFiles) {
  app::Runner runner(tiny(with_gas({"output.vtk_every=0.002", "output.vtk_compression=none",
                                    "inlet.velocity=0.5"})),
                     pour_only(true));
  ASSERT_TRUE(eventually([&] { return runner.latest() != nullptr; }));
  const double t0 = runner.latest()->time_since_gas_on;  // the .pvd clock: since gas-on
  ASSERT_GE(t0, 0);
  runner.send(command(Kind::start_recording, 0, dir_ / "rec"));
  for (int k = 0; k < 35; ++k) runner.send(command(Kind::step_once));
  runner.send(command(Kind::stop_recording));
  runner.send(command(Kind::save_snapshot, 0, dir_ / "saved" / "snap"));
  // The recording is finished off the simulation thread; its counts arrive when it is done.
  ASSERT_TRUE(eventually(
      [&] { return runner.applied().size() == 38 && runner.status().recordings_finishing == 0; }));
  const app::RunnerStatus st = runner.status();
  EXPECT_FALSE(st.recording);
  EXPECT_EQ(st.frames_recorded, 0u);
  EXPECT_EQ(st.vtk_files_recorded, 4u) << st.note;  // steps 0, 10, 20, 30 of the recording
  EXPECT_EQ(st.recording_dir, dir_ / "rec");

  const auto entries = render::PvdSeries::read(dir_ / "rec" / "vtk" / "particles.pvd");
  ASSERT_EQ(entries.size(), 4u);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    EXPECT_NEAR(entries[k].time, t0 + 0.002 * static_cast<double>(k), 1e-9);
    const auto back = render::read_particles_snapshot(dir_ / "rec" / "vtk" / entries[k].file);
    EXPECT_EQ(back->size(), 500u);
    EXPECT_EQ(back->time, static_cast<double>(back->step) * runner.latest()->dt);  // since pour
    EXPECT_EQ(back->time_since_gas_on, entries[k].time);
  }
  EXPECT_EQ(render::PvdSeries::read(dir_ / "rec" / "vtk" / "gas.pvd").size(), 4u);
  EXPECT_FALSE(fs::exists(dir_ / "rec" / "frames"));

  EXPECT_EQ(entries[0].file, "particles_000000.vtu");
  EXPECT_TRUE(fs::exists(dir_ / "rec" / "vtk" / "column.vtp"));
  EXPECT_TRUE(fs::exists(dir_ / "rec" / "vtk" / "open_in_paraview.py"));
  const auto saved = render::read_particles_snapshot(dir_ / "saved" / "snap.vtu");
  EXPECT_EQ(saved->size(), 500u);
  EXPECT_EQ(saved->step, runner.latest()->step);
  EXPECT_EQ(saved->inlet_velocity, 0.5);
  EXPECT_FALSE(render::read_gas_vti(dir_ / "saved" / "snap.vti").empty());
}

// Quit while recording: the folder gets a checkpoint of the moment (angle and U as the sliders
// left them), and `fluidbed run --resume DIR` (app::run_headless) goes on from it for the case's
// time.end more, numbering its VTK files after the recording's.
TEST_F(RunnerTest, StoppingARecordingCheckpointsItForResume) {
  const fs::path rec = dir_ / "rec";
  std::int64_t stopped_at = 0;
  {
    app::Runner runner(
        tiny(with_gas({"output.vtk_every=0.002", "output.vtk_compression=none",
                       "inlet.velocity=0.5", "time.end=0.004", "output.every=0.002"})),
        pour_only(true));
    ASSERT_TRUE(eventually([&] { return runner.latest() != nullptr; }));
    runner.send(command(Kind::start_recording, 0, rec));
    runner.send(command(Kind::set_angle, 35));
    runner.send(command(Kind::set_inlet_velocity, 0.7));
    for (int k = 0; k < 25; ++k) runner.send(command(Kind::step_once));
    ASSERT_TRUE(eventually([&] { return runner.applied().size() == 28; }));
    stopped_at = runner.status().step;
    runner.stop();
    EXPECT_NE(runner.status().note.find("checkpointed the recording"), std::string::npos)
        << runner.status().note;
  }
  const std::vector<fs::path> files = app::checkpoints(rec);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_NE(files[0].filename().string().find(std::to_string(stopped_at)), std::string::npos);
  sim::CheckpointExtras extras = sim::read_checkpoint_extras(files[0]);
  const sim::Case c = sim::load_case_string(extras.case_toml);
  EXPECT_EQ(c.column.angle_deg, 35);
  EXPECT_EQ(c.inlet.velocity, 0.7);
  EXPECT_EQ(extras.numbers["run_step"], 25);
  EXPECT_EQ(extras.numbers["vtk"], 3);                        // recording steps 0, 10, 20
  EXPECT_NEAR(c.time.end, 25 * c.derived.dt + 0.004, 1e-12);  // 0.004 s more

  app::RunOptions resume;
  resume.out_dir = rec;
  resume.resume = true;
  resume.progress = false;
  ASSERT_EQ(app::run_headless(sim::Case{}, resume), 0);
  EXPECT_TRUE(fs::exists(rec / "particles_final.csv"));
  const auto entries = render::PvdSeries::read(rec / "vtk" / "particles.pvd");
  ASSERT_GT(entries.size(), 3u);  // the recording's 3, then the resumed run's
  EXPECT_EQ(entries[3].file, "particles_000003.vtu");
  const auto last = render::read_particles_snapshot(rec / "vtk" / entries.back().file);
  EXPECT_GT(last->step, stopped_at);
  EXPECT_EQ(last->angle_deg, 35);
  EXPECT_EQ(last->inlet_velocity, 0.7);
}

// Once the bed is there: a recording of 250 single steps (0.05 s) into dir, then stop (252
// commands in all).
void record_frames(app::Runner& runner, const fs::path& dir) {
  ASSERT_TRUE(eventually([&] { return runner.latest() != nullptr; }));
  runner.send(command(Kind::start_recording, 0, dir));
  for (int k = 0; k < 250; ++k) runner.send(command(Kind::step_once));
  runner.send(command(Kind::stop_recording));
}

// A case with no output cadence records 0.02 s frames (and a movie). GL: not under TSan.
TEST_F(RunnerTest, RecordingWithoutACadenceWritesFrames) {
#if defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "frames need Mesa, which TSan is not run over";
#endif
  app::Runner runner(tiny({"output.resolution=[96,64]"}), pour_only(true));
  record_frames(runner, dir_);
  ASSERT_TRUE(eventually(
      [&] { return runner.applied().size() == 252 && runner.status().recordings_finishing == 0; }));
  const app::RunnerStatus st = runner.status();
  EXPECT_EQ(st.frames_recorded, 3u) << st.note;  // t = 0, 0.02, 0.04 s
  EXPECT_EQ(st.vtk_files_recorded, 0u);
  EXPECT_TRUE(fs::exists(dir_ / "frames" / "frame_000002.png"));
  EXPECT_FALSE(fs::exists(dir_ / "frames" / "frame_000003.png"));
  EXPECT_TRUE(fs::exists(dir_ / "movie.mp4")) << st.note;  // needs ffmpeg
}

// Stopping a recording hands its last frames and the movie to a thread of their own: the bed
// steps on (here: 100 step_once commands are all applied while the movie may still be made), the
// status counts the recording as finishing until it is done, and a runner destroyed meanwhile
// still leaves the whole movie. VTK files here (TSan); the movie test below needs Mesa.
TEST_F(RunnerTest, StoppedRecordingIsFinishedOffTheSimulationThread) {
  {
    app::Runner runner(tiny(with_gas({"output.vtk_every=0.002", "output.vtk_compression=none"})),
                       pour_only(true));
    ASSERT_TRUE(eventually([&] { return runner.latest() != nullptr; }));
    runner.send(command(Kind::start_recording, 0, dir_ / "a"));
    for (int k = 0; k < 25; ++k) runner.send(command(Kind::step_once));
    runner.send(command(Kind::stop_recording));
    // A second recording to the same folder waits for the first before it clears the folder.
    runner.send(command(Kind::start_recording, 0, dir_ / "a"));
    for (int k = 0; k < 15; ++k) runner.send(command(Kind::step_once));
    runner.send(command(Kind::stop_recording));
    ASSERT_TRUE(eventually([&] {
      return runner.applied().size() == 44 && runner.status().recordings_finishing == 0;
    }));
    const app::RunnerStatus st = runner.status();
    EXPECT_FALSE(st.recording);
    EXPECT_EQ(st.vtk_files_recorded, 2u) << st.note;  // steps 0 and 10 of the second recording
    EXPECT_EQ(render::PvdSeries::read(dir_ / "a" / "vtk" / "particles.pvd").size(), 2u);
    // The first recording's files went when the second began.
    EXPECT_FALSE(fs::exists(dir_ / "a" / "vtk" / "particles_000002.vtu"));
  }
  {
    app::Runner runner(tiny(with_gas({"output.vtk_every=0.002", "output.vtk_compression=none"})),
                       pour_only(true));
    ASSERT_TRUE(eventually([&] { return runner.latest() != nullptr; }));
    runner.send(command(Kind::start_recording, 0, dir_ / "b"));
    for (int k = 0; k < 35; ++k) runner.send(command(Kind::step_once));
    runner.send(command(Kind::stop_recording));
    ASSERT_TRUE(eventually([&] { return runner.applied().size() == 37; }));
  }  // destroyed at once: the recording is still finished
  EXPECT_EQ(render::PvdSeries::read(dir_ / "b" / "vtk" / "particles.pvd").size(), 4u);
}

// The movie of a stopped recording is written while the runner goes on, and a runner stopped
// while ffmpeg runs waits for it: the movie is whole.
TEST_F(RunnerTest, MovieOfAStoppedRecordingIsWrittenWhenTheRunnerStops) {
#if defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "frames need Mesa, which TSan is not run over";
#endif
  {
    app::Runner runner(tiny({"output.resolution=[96,64]"}), pour_only(true));
    record_frames(runner, dir_);
    ASSERT_TRUE(eventually([&] { return runner.applied().size() == 252; }));
  }
  ASSERT_TRUE(fs::exists(dir_ / "movie.mp4"));  // needs ffmpeg
  EXPECT_GT(fs::file_size(dir_ / "movie.mp4"), 0u);
  EXPECT_FALSE(fs::exists(dir_ / "movie.tmp.mp4"));
}

}  // namespace
