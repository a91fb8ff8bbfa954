#include "app/run/data_paths.h"

#include <system_error>

namespace app {

namespace fs = std::filesystem;

namespace {

// The running executable (Linux), or empty.
fs::path executable() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe;
}

bool present(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

// A case file as given: the file, or FOLDER/case.toml.
fs::path case_in(const fs::path& p) {
  std::error_code ec;
  if (fs::is_directory(p, ec)) return present(p / "case.toml") ? p / "case.toml" : fs::path();
  return present(p) ? p : fs::path();
}

}  // namespace

std::vector<fs::path> data_dirs() {
  std::vector<fs::path> dirs;
  if (const fs::path exe = executable(); !exe.empty()) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "fluidbed";
    if (present(installed)) dirs.push_back(installed);
  }
#ifdef FLUIDBED_SOURCE_DIR
  if (present(FLUIDBED_SOURCE_DIR)) dirs.emplace_back(FLUIDBED_SOURCE_DIR);
#endif
  return dirs;
}

std::string resolve_case_path(const std::string& path) {
  const fs::path given(path);
  if (const fs::path here = case_in(given); !here.empty()) return here.string();
  if (given.is_relative())
    for (const fs::path& dir : data_dirs())
      if (const fs::path there = case_in(dir / given); !there.empty()) return there.string();
  return path;
}

fs::path find_data(const fs::path& relative) {
  if (present(relative)) return relative;
  if (relative.is_relative())
    for (const fs::path& dir : data_dirs())
      if (present(dir / relative)) return dir / relative;
  return {};
}

fs::path text_font(const std::string& configured) {
  if (!configured.empty()) return fs::path(configured);
  if (fs::path own = find_data("assets/fonts/ui.ttf"); !own.empty()) return own;
  const fs::path dejavu = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  std::error_code error;
  return fs::is_regular_file(dejavu, error) ? dejavu : fs::path();
}

}  // namespace app
