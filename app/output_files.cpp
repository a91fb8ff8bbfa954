#include "app/output_files.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace app {

void write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
    f << text;
    f.flush();
    if (!f) throw std::runtime_error("write failed: " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

ProgressLine::ProgressLine(std::string label, double t_end, bool enabled)
    : label_(std::move(label)), t_end_(t_end), enabled_(enabled) {
  start_ = last_ = std::chrono::steady_clock::now();
}

void ProgressLine::update(double t, double rate) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (t_start_ < 0) t_start_ = t;
  if (std::chrono::duration<double>(now - last_).count() < 0.5) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double done = t - t_start_;
  const double eta = done > 0 ? wall * (t_end_ - t) / done : 0.0;
  std::fprintf(stderr,
               "\r%s t = %.3f/%.3f s | %.3g particle-steps/s | sim/wall %.3g | ETA %.0f s   ",
               label_.c_str(), t, t_end_, rate, wall > 0 ? done / wall : 0.0, eta);
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (!enabled_) return;
  std::fprintf(stderr, "\n");
}

}  // namespace app
