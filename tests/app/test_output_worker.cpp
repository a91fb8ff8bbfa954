// The output worker: every snapshot pushed is written, in order; a full queue holds the producer
// back; a failure on the worker reaches the producer with the path named. The movie of its frames,
// in a folder whose name a shell would misread, and a failing ffmpeg reported. `fluidbed render`
// from a .vtu series and from an old .vtp one.
#include "render/vtk_export.h"

#include "app/run/output_worker.h"
#include "app/run/process.h"
#include "app/run/rerender.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;

std::shared_ptr<const sim::Snapshot> snapshot_at(double time, int n = 50) {
  auto s = std::make_shared<sim::Snapshot>();
  s->time = time;
  s->box.lx = 0.02;
  s->box.ly = 0.15;
  s->box.lz = 0.3;
  for (int i = 0; i < n; ++i) {
    for (auto* a : {&s->vx, &s->vy, &s->vz, &s->wx, &s->wy, &s->wz, &s->fx, &s->fy, &s->fz})
      a->push_back(0);
    s->x.push_back(0.01);
    s->y.push_back(0.005 + 0.0028 * i);
    s->z.push_back(0.01 + time);  // the bed rises with time: frames differ
    s->radius.push_back(0.002);
    s->group.push_back(i % 2);
  }
  return s;
}

class OutputWorkerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fluidbed_worker_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  app::OutputPlan plan(bool frames, bool vtk, std::size_t capacity) const {
    app::OutputPlan p;
    if (frames) p.frames_dir = dir_ / "frames";
    if (vtk) p.vtk_dir = dir_ / "vtk";
    p.view.width = 96;
    p.view.height = 64;
    p.vtk.compression = sim::VtkCompression::none;
    p.queue_capacity = capacity;
    return p;
  }
  fs::path dir_;
};

TEST_F(OutputWorkerTest, EverySnapshotIsWrittenInOrder) {
  app::OutputWorker worker(plan(true, true, 2));
  const int n = 12;
  for (int k = 0; k < n; ++k) worker.push(snapshot_at(0.01 * k), k % 3 == 0, true);
  worker.finish();
  const app::OutputStats st = worker.stats();
  EXPECT_EQ(st.frames, 4u);  // k = 0, 3, 6, 9
  EXPECT_EQ(st.vtk_files, static_cast<std::size_t>(n));
  const auto entries = render::PvdSeries::read(dir_ / "vtk" / "particles.pvd");
  ASSERT_EQ(entries.size(), static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(entries[static_cast<std::size_t>(k)].time, 0.01 * k);
    const auto back = render::read_particles_snapshot(dir_ / "vtk" / entries[k].file);
    EXPECT_EQ(back->time, 0.01 * k);
  }
  for (int f = 0; f < 4; ++f)
    EXPECT_TRUE(fs::exists(dir_ / "frames" / app::frame_name(static_cast<std::size_t>(f))));
  EXPECT_FALSE(fs::exists(dir_ / "frames" / app::frame_name(4)));
}

TEST_F(OutputWorkerTest, RerenderReadsVtuSeriesAndOldVtpSeries) {
  for (const sim::ParticleFormat format : {sim::ParticleFormat::vtu, sim::ParticleFormat::vtp}) {
    const fs::path run = dir_ / std::string(sim::name_of(format));
    SCOPED_TRACE(run.string());
    render::VtkExporter exporter(run / "vtk", {sim::VtkCompression::none, format});
    for (int k = 0; k < 3; ++k) exporter.write(*snapshot_at(0.01 * k));
    ASSERT_EQ(render::PvdSeries::read(run / "vtk" / "particles.pvd")[2].file,
              std::string("particles_000002") + render::particle_extension(format));
    app::RerenderOptions options;
    options.run_dir = run;
    options.view.width = 96;
    options.view.height = 64;
    options.movie = false;
    options.progress = false;
    ASSERT_EQ(app::rerender(options), 0);
    for (std::size_t f = 0; f < 3; ++f)
      EXPECT_TRUE(fs::exists(run / "rerender" / "frames" / app::frame_name(f))) << f;
  }
}

// `fluidbed render` names the tracer groups, crops the view and cuts a 3-D gas as the run's case
// did (its summary.json); --view-height and --slice-x override the case; without a summary the
// groups are numbered, the whole column drawn, a 3-D gas averaged over the depth.
TEST_F(OutputWorkerTest, RerenderTakesGroupNamesViewHeightAndSliceFromTheRun) {
  app::RerenderOptions options;
  options.run_dir = dir_;
  EXPECT_TRUE(app::run_view(options).view.group_names.empty());
  EXPECT_EQ(app::run_view(options).view.view_height, 0.0);
  EXPECT_EQ(app::run_view(options).slice_x, -1.0);
  sim::Case run = sim::load_case_string(
      "[column]\nheight = 0.6\ndepth = 0.06\n[particles]\ncount = 2000\ntracer = "
      "\"left_right\"\n[gas]\ncells = [4, 15, 100]\n[output]\nview_height = 0.25\nslice_x = "
      "0.02\n");
  std::ofstream(dir_ / "summary.json") << nlohmann::json{{"case_toml", sim::to_toml(run)}}.dump();
  const app::RunView view = app::run_view(options);
  EXPECT_EQ(view.view.group_names,
            (std::vector<std::string>{"upper-wall half at start", "lower-wall half at start"}));
  EXPECT_EQ(view.view.view_height, 0.25);
  EXPECT_EQ(view.slice_x, 0.02);
  options.view_height = 0.0;  // --view-height 0: the whole column
  options.slice_x = -1.0;     // --slice-x -1: the depth average
  EXPECT_EQ(app::run_view(options).view.view_height, 0.0);
  EXPECT_EQ(app::run_view(options).slice_x, -1.0);
}

// A rerender draws the bubbles' tracks as the run's frames do: a bubble rising 20 mm a frame
// through a bed of particles is one track of three centroids by the third frame; a frame whose
// particles give no bed height (a radius of 0: a crafted file) ends the tracking with a warning,
// and the rerender goes on.
sim::Snapshot bubble_frame(double t, double z_bubble) {
  sim::Snapshot s;
  s.time = s.time_since_gas_on = t;
  s.box = {0.02, 0.15, 0.4};
  const double r = 0.005;
  for (double z = r; z < 0.3; z += 2 * r)
    for (double y = r; y < 0.15; y += 2 * r)
      for (double x = r; x < 0.02; x += 2 * r) {
        s.x.push_back(x);
        s.y.push_back(y);
        s.z.push_back(z);
        s.radius.push_back(r);
      }
  s.gas.ny = 15;
  s.gas.nz = 40;
  s.gas.dy = s.gas.dz = 0.01;
  for (int k = 0; k < s.gas.nz; ++k)
    for (int j = 0; j < s.gas.ny; ++j) {
      const double y = (j + 0.5) * 0.01, z = (k + 0.5) * 0.01;
      const bool bubble = std::hypot(y - 0.075, z - z_bubble) < 0.025;
      s.gas.eps.push_back(z > 0.3 ? 1.0 : (bubble ? 0.95 : 0.42));
    }
  return s;
}

TEST(RerenderTracks, ARisingBubbleIsOneTrackAndABadFrameEndsTheTracking) {
  app::FrameTracks tracks(0.8);
  sim::Snapshot a = bubble_frame(0.10, 0.10), b = bubble_frame(0.12, 0.12),
                c = bubble_frame(0.14, 0.14);
  tracks.add(a);
  tracks.add(b);
  tracks.add(c);
  ASSERT_EQ(c.bubble_paths.size(), 1u);
  ASSERT_EQ(c.bubble_paths[0].z.size(), 3u);
  EXPECT_NEAR(c.bubble_paths[0].z[0], 0.10, 0.005);
  EXPECT_NEAR(c.bubble_paths[0].z[2], 0.14, 0.005);
  sim::Snapshot bad = bubble_frame(0.16, 0.16);
  bad.radius[7] = 0.0;
  tracks.add(bad);
  EXPECT_FALSE(tracks.tracking());
  EXPECT_TRUE(bad.bubble_paths.empty());
  sim::Snapshot d = bubble_frame(0.18, 0.18);
  tracks.add(d);  // no tracker: drawn without tracks
  EXPECT_TRUE(d.bubble_paths.empty());
  EXPECT_FALSE(app::FrameTracks(0.0).tracking());
}

TEST_F(OutputWorkerTest, AFullQueueHoldsTheProducerBack) {
  // One slot, frames that take milliseconds each (the first also sets up the GL context): the
  // producer, which pushes at once, must wait; nothing is dropped.
  app::OutputWorker worker(plan(true, false, 1));
  for (int k = 0; k < 6; ++k) worker.push(snapshot_at(0.01 * k, 2000), true, false);
  worker.finish();
  const app::OutputStats st = worker.stats();
  EXPECT_EQ(st.frames, 6u);
  EXPECT_GT(st.wait_seconds, 0.0);
  EXPECT_GT(st.render_seconds, 0.0);
}

TEST_F(OutputWorkerTest, AWorkerFailureReachesTheProducerWithThePath) {
  std::ofstream(dir_ / "blocker") << "a file where the vtk folder should go";
  app::OutputPlan p = plan(false, true, 2);
  p.vtk_dir = dir_ / "blocker" / "vtk";
  app::OutputWorker worker(p);
  worker.push(snapshot_at(0), false, true);
  try {
    worker.finish();
    FAIL() << "finish() did not report the failure";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("blocker"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(worker.finish());  // reported once
}

TEST_F(OutputWorkerTest, NothingAskedNothingWritten) {
  app::OutputWorker worker(plan(false, false, 2));
  worker.push(snapshot_at(0), true, true);  // no folders planned: ignored
  worker.finish();
  EXPECT_EQ(worker.stats().frames, 0u);
  EXPECT_EQ(worker.stats().vtk_files, 0u);
}

// ffmpeg gets the paths as they are: an apostrophe, spaces, `$(...)`, ';' and '%' in the run's
// folder name still make the movie (through a shell they broke it, or ran what they named).
TEST_F(OutputWorkerTest, TheMovieIsMadeInAFolderNamedWithQuotesAndSpaces) {
  if (app::find_program("ffmpeg").empty()) GTEST_SKIP() << "no ffmpeg";
  for (const std::string name : {"it's a run", "x'; touch pwned; '$(touch pwned) 100%d"}) {
    const fs::path out = dir_ / name;
    app::OutputPlan p = plan(true, false, 2);
    p.frames_dir = out / "frames";
    app::OutputWorker worker(p);
    for (int k = 0; k < 3; ++k) worker.push(snapshot_at(0.01 * k), true, false);
    worker.finish();
    ASSERT_EQ(worker.stats().frames, 3u);
    const std::string problem = app::make_movie(p.frames_dir, out / "movie.mp4", 10);
    EXPECT_EQ(problem, "") << name;
    ASSERT_TRUE(fs::exists(out / "movie.mp4")) << name;
    EXPECT_GT(fs::file_size(out / "movie.mp4"), 0u);
    EXPECT_FALSE(fs::exists(out / "movie.tmp.mp4"));
    EXPECT_FALSE(fs::exists(out / "movie.ffmpeg.log"));  // removed after a success
  }
  EXPECT_FALSE(fs::exists("pwned"));
  EXPECT_FALSE(fs::exists(dir_ / "pwned"));
}

TEST_F(OutputWorkerTest, AFailingFfmpegIsReportedWithItsLog) {
  if (app::find_program("ffmpeg").empty()) GTEST_SKIP() << "no ffmpeg";
  fs::create_directories(dir_ / "no frames");
  const std::string problem = app::make_movie(dir_ / "no frames", dir_ / "movie.mp4", 10);
  EXPECT_NE(problem.find("ffmpeg failed (exit status "), std::string::npos) << problem;
  EXPECT_NE(problem.find("movie.ffmpeg.log"), std::string::npos) << problem;
  EXPECT_FALSE(fs::exists(dir_ / "movie.mp4"));
  EXPECT_FALSE(fs::exists(dir_ / "movie.tmp.mp4"));
  EXPECT_GT(fs::file_size(dir_ / "movie.ffmpeg.log"), 0u);  // what ffmpeg said
}

}  // namespace
