// Child processes without a shell: the arguments reach the program verbatim (nothing in them is
// run), its output lands in the log, and its exit status comes back.
#include "app/run/process.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class ProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fluidbed_process_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            " it's here");
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ProcessTest, ArgumentsArePassedVerbatimAndNothingInThemRuns) {
  const std::string pwned = (dir_ / "pwned").string();
  const std::string arg = "a  b 'c' \"d\" $(touch " + pwned + ") `touch " + pwned + "`; touch " +
                          pwned + " | touch " + pwned + " && * ~ \\ \n end";
  const fs::path log = dir_ / "printf's out.log";
  EXPECT_EQ(app::run_process({"printf", "%s|%s", arg, "second arg"}, log), 0);
  EXPECT_EQ(read(log), arg + "|second arg");
  // The same through a script that only expands its arguments in quotes, into a file it names.
  const fs::path file = dir_ / "o'ut $(x); y.txt";
  EXPECT_EQ(
      app::run_process({"/bin/sh", "-c", "printf %s \"$1\" > \"$2\"", "sh", arg, file.string()}),
      0);
  EXPECT_EQ(read(file), arg);
  EXPECT_FALSE(fs::exists(pwned));
}

TEST_F(ProcessTest, StdoutAndStderrGoToTheLogStdinIsEmpty) {
  const fs::path log = dir_ / "log";
  EXPECT_EQ(app::run_process({"/bin/sh", "-c", "echo out; echo err >&2; cat"}, log), 0);
  EXPECT_EQ(read(log), "out\nerr\n");
  std::ofstream(log) << "old text";
  EXPECT_EQ(app::run_process({"/bin/sh", "-c", "echo new"}, log), 0);
  EXPECT_EQ(read(log), "new\n");                                    // truncated, not appended
  EXPECT_EQ(app::run_process({"/bin/sh", "-c", "echo quiet"}), 0);  // no log: /dev/null
}

TEST_F(ProcessTest, TheExitStatusComesBack) {
  EXPECT_EQ(app::run_process({"/bin/sh", "-c", "exit 3"}), 3);
  EXPECT_EQ(app::run_process({"/bin/sh", "-c", "kill -TERM $$"}), 128 + SIGTERM);
  EXPECT_EQ(app::run_process({"fluidbed-no-such-program"}), 127);
  EXPECT_EQ(app::run_process({(dir_ / "missing").string()}), 127);
  EXPECT_EQ(app::run_process({}), 127);
  EXPECT_EQ(app::run_process({"true"}, dir_ / "no such dir" / "log"), 127);  // log not opened
}

TEST(FindProgram, LooksOnPathLikeCommandV) {
  EXPECT_EQ(app::find_program("sh").filename(), "sh");
  EXPECT_TRUE(app::find_program("fluidbed-no-such-program").empty());
  EXPECT_EQ(app::find_program("/bin/sh"), fs::path("/bin/sh"));
  EXPECT_TRUE(app::find_program("/nonexistent/sh").empty());
}

TEST(CommandLine, QuotesWhatAShellWouldRead) {
  EXPECT_EQ(app::command_line({"ffmpeg", "-i", "a b/it's", "x"}), "ffmpeg -i 'a b/it'\\''s' x");
  EXPECT_EQ(app::command_line({"echo", ""}), "echo ''");
}

}  // namespace
