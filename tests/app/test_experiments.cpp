// The reader of the paper's reference values (app/experiments/reference.h): reference.toml beside
// a case, as cases/default/reference.toml documents it.
#include "app/experiments/reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

class ReferenceFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fluidbed_reference_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& text) {
    const fs::path file = dir_ / "reference.toml";
    std::ofstream(file) << text;
    return file;
  }
  // The message read_reference throws for `text`, "" when it does not throw.
  std::string refusal(const std::string& text) {
    try {
      app::read_reference(write(text));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(ReferenceFile, ReadsTheDefaultCasesValues) {
  const app::PaperReference ref =
      app::read_reference(fs::path(FLUIDBED_SOURCE_DIR) / "cases/default/reference.toml");
  ASSERT_TRUE(ref.found);
  EXPECT_DOUBLE_EQ(ref.umf_at(0), 2.1);
  EXPECT_DOUBLE_EQ(ref.umf_at(30), 1.5);
  EXPECT_TRUE(std::isnan(ref.umf_at(10)));  // the paper gives none there
  EXPECT_DOUBLE_EQ(ref.best_mixing_angle_deg, 10);
}

TEST_F(ReferenceFile, TheQuickBedHasTheSamePaperValues) {
  const app::PaperReference quick =
      app::read_reference(app::reference_beside(FLUIDBED_SOURCE_DIR "/cases/umf_quick/case.toml"));
  ASSERT_TRUE(quick.found);
  EXPECT_DOUBLE_EQ(quick.umf_at(0), 2.1);
  EXPECT_DOUBLE_EQ(quick.umf_at(30), 1.5);
  EXPECT_DOUBLE_EQ(quick.best_mixing_angle_deg, 10);
}

TEST_F(ReferenceFile, AGoodFileWithIntegersAndFloats) {
  const app::PaperReference ref = app::read_reference(
      write("[[umf]]\nangle_deg = 0\nvelocity = 2\n[[umf]]\nangle_deg = 12.5\nvelocity = 1.75\n"
            "[mixing]\nbest_angle_deg = 20\n"));
  ASSERT_TRUE(ref.found);
  ASSERT_EQ(ref.umf.size(), 2u);
  EXPECT_DOUBLE_EQ(ref.umf_at(0), 2.0);
  EXPECT_DOUBLE_EQ(ref.umf_at(12.5), 1.75);
  EXPECT_DOUBLE_EQ(ref.best_mixing_angle_deg, 20);
}

TEST_F(ReferenceFile, KeysAreOptional) {
  const app::PaperReference ref = app::read_reference(write("# nothing the paper gives\n"));
  EXPECT_TRUE(ref.found);
  EXPECT_TRUE(ref.umf.empty());
  EXPECT_TRUE(std::isnan(ref.umf_at(0)));
  EXPECT_TRUE(std::isnan(ref.best_mixing_angle_deg));
}

TEST_F(ReferenceFile, AMissingFileIsNoValuesNotAnError) {
  const app::PaperReference ref = app::read_reference(dir_ / "reference.toml");
  EXPECT_FALSE(ref.found);
  EXPECT_EQ(ref.file, dir_ / "reference.toml");
  EXPECT_TRUE(ref.umf.empty());
  EXPECT_TRUE(std::isnan(ref.umf_at(0)));
  EXPECT_TRUE(std::isnan(ref.best_mixing_angle_deg));
  // A case that is not a file (from a string) has no file beside it.
  EXPECT_TRUE(app::reference_beside("<string>").empty());
  EXPECT_FALSE(app::read_reference(app::reference_beside("<string>")).found);
}

TEST_F(ReferenceFile, AMalformedValueNamesTheKey) {
  EXPECT_NE(refusal("[[umf]]\nangle_deg = 0\nvelocity = \"fast\"\n").find("umf[0].velocity"),
            std::string::npos);
  EXPECT_NE(refusal("[[umf]]\nangle_deg = 0\nvelocity = 2.1\n[[umf]]\nvelocity = 1.5\n")
                .find("umf[1].angle_deg: missing"),
            std::string::npos);
  EXPECT_NE(refusal("[[umf]]\nangle_deg = 0\nvelocity = -1\n").find("umf[0].velocity: must be > 0"),
            std::string::npos);
  EXPECT_NE(refusal("[mixing]\nbest_angle_deg = [10]\n").find("mixing.best_angle_deg"),
            std::string::npos);
  EXPECT_NE(refusal("[mixing]\nbest_angel_deg = 10\n").find("mixing.best_angel_deg: unknown key"),
            std::string::npos);
  EXPECT_NE(refusal("umf = 2.1\n").find("umf: must be an array of tables"), std::string::npos);
  EXPECT_NE(refusal("[[umf]\n").find("not valid TOML"), std::string::npos);
}

}  // namespace
