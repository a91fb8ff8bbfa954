// The run folder's rules: resume deletes only the temporary names FluidBed itself writes.
#include "app/run/run_directory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

class PartialFiles : public testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() / ("fluidbed_partial_" + std::to_string(::getpid()) + "_" +
                                     testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    for (const char* sub : {"frames", "vtk", "checkpoint", "my"})
      fs::create_directories(dir_ / sub);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path touch(const std::string& relative) {
    std::ofstream(dir_ / relative) << "x";
    return dir_ / relative;
  }
  fs::path dir_;
};

TEST_F(PartialFiles, OnlyFluidBedsOwnTemporaryNamesAreRemoved) {
  const std::vector<std::string> ours = {"summary.json.tmp",
                                         "diagnostics.csv.tmp",
                                         "movie.tmp.mp4",
                                         "frames/frame_000012.png.tmp.png",
                                         "vtk/particles_000003.vtp.tmp",
                                         "vtk/gas_000003.vti.tmp",
                                         "vtk/particles.pvd.tmp",
                                         "checkpoint/step_000000001000.fbck.tmp"};
  const std::vector<std::string> users = {"notes.tmp",           "my/a.tmp.py",
                                          "my/summary.json.tmp", "draft.tmp.txt",
                                          "frames/notes.tmp",    "old.tmp.mp4.bak"};
  for (const auto& f : ours) touch(f);
  for (const auto& f : users) touch(f);
  EXPECT_EQ(app::remove_partial_files(dir_), ours.size());
  for (const auto& f : ours) EXPECT_FALSE(fs::exists(dir_ / f)) << f << " was left";
  for (const auto& f : users) EXPECT_TRUE(fs::exists(dir_ / f)) << f << " (a user's) was deleted";
}

TEST_F(PartialFiles, ALinkNamedLikeATemporaryIsNotFollowedOrRemoved) {
  const fs::path target = touch("my/keep.csv");
  fs::create_symlink(target, dir_ / "diagnostics.csv.tmp");
  EXPECT_EQ(app::remove_partial_files(dir_), 0u);
  EXPECT_TRUE(fs::exists(target));
  EXPECT_TRUE(fs::is_symlink(dir_ / "diagnostics.csv.tmp"));
}

}  // namespace
