#include "app/run/output_files.h"

#include "sim/gas_step.h"
#include "sim/snapshot.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace app {

std::string write_error_cause(int error) {
  if (error == ENOSPC) return "the disk is full (" + std::string(std::strerror(error)) + ")";
  if (error == EDQUOT)
    return "the disk quota is used up (" + std::string(std::strerror(error)) + ")";
  if (error == EFBIG)
    return "the file is larger than allowed (" + std::string(std::strerror(error)) + ")";
  return error != 0 ? std::string(std::strerror(error)) : std::string("not writable?");
}

void write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  errno = 0;
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f)
      throw std::runtime_error("cannot write " + tmp.string() + ": " + write_error_cause(errno));
    f << text;
    f.flush();
    if (!f) {
      const int error = errno;
      f.close();
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);  // no half-written file is left
      throw std::runtime_error("write failed: " + tmp.string() + ": " + write_error_cause(error));
    }
  }
  std::filesystem::rename(tmp, path);
}

void reserve_space(const std::filesystem::path& dir) {
  const std::filesystem::path reserve = dir / kReserveFile;
  std::ofstream f(reserve, std::ios::binary | std::ios::trunc);
  const std::string zeros(kReserveBytes, '\0');
  f.write(zeros.data(), static_cast<std::streamsize>(zeros.size()));
  f.flush();
  if (!f) {  // no room even for that: the run's first write will say so
    f.close();
    std::error_code ignored;
    std::filesystem::remove(reserve, ignored);
  }
}

void release_space(const std::filesystem::path& dir) {
  std::error_code ignored;
  std::filesystem::remove(dir / kReserveFile, ignored);
}

void write_particles_csv(const std::filesystem::path& path, const sim::Snapshot& s) {
  std::string text =
      "id,group,x [m],y [m],z [m],vx [m/s],vy [m/s],vz [m/s],wx [rad/s],wy [rad/s],wz "
      "[rad/s],radius [m]\n";
  text.reserve(text.size() + s.size() * 160);
  char line[512];
  for (std::size_t k = 0; k < s.size(); ++k) {
    const int len = std::snprintf(line, sizeof line,
                                  "%zu,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", k,
                                  s.group[k], s.x[k], s.y[k], s.z[k], s.vx[k], s.vy[k], s.vz[k],
                                  s.wx[k], s.wy[k], s.wz[k], s.radius[k]);
    text.append(line, static_cast<std::size_t>(len));
  }
  write_file_atomic(path, text);
}

void write_gas_csv(const std::filesystem::path& path, const sim::GasState& gas) {
  const sim::GasGrid& g = gas.grid;
  std::string text = "j,k,y [m],z [m],eps,p [Pa],vy [m/s],vz [m/s]\n";
  char line[256];
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) {
      const auto c = static_cast<std::size_t>(g.cell(j, k));
      const double vy = 0.5 * (gas.v[static_cast<std::size_t>(g.vface(j, k))] +
                               gas.v[static_cast<std::size_t>(g.vface(j + 1, k))]);
      const double vz = 0.5 * (gas.w[static_cast<std::size_t>(g.wface(j, k))] +
                               gas.w[static_cast<std::size_t>(g.wface(j, k + 1))]);
      const int len =
          std::snprintf(line, sizeof line, "%d,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", j, k,
                        (j + 0.5) * g.dy, (k + 0.5) * g.dz, gas.eps[c], gas.p[c], vy, vz);
      text.append(line, static_cast<std::size_t>(len));
    }
  write_file_atomic(path, text);
}

void write_bubbles_csv(const std::filesystem::path& path,
                       const std::vector<sim::BubbleRecord>& records) {
  std::string text =
      "time [s],track,area [m^2],diameter [m],y [m],z [m],aspect,cells,wall,distributor,volume "
      "[m^3]\n";
  text.reserve(text.size() + records.size() * 96);
  char line[256];
  for (const sim::BubbleRecord& r : records) {
    const sim::Bubble& b = r.bubble;
    const int len =
        std::snprintf(line, sizeof line, "%.9g,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%d,%d,%.6g\n", r.time,
                      b.track, b.area, b.diameter, b.y, b.z, b.aspect, b.cells, b.wall ? 1 : 0,
                      b.distributor ? 1 : 0, b.volume);
    text.append(line, static_cast<std::size_t>(len));
  }
  write_file_atomic(path, text);
}

ProgressLine::ProgressLine(std::string label, double t_end, bool enabled, bool open_ended)
    : label_(std::move(label)),
      t_end_(t_end),
      enabled_(enabled),
      open_ended_(open_ended),
      tty_(isatty(fileno(stderr)) != 0) {
  start_ = last_ = std::chrono::steady_clock::now();
}

void ProgressLine::update(double t, double rate) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (t_start_ < 0) t_start_ = t;
  const double span = t_end_ - t_start_;
  const int tenths = span > 0 ? static_cast<int>(10 * (t - t_start_) / span) : 0;
  if (tty_) {
    if (std::chrono::duration<double>(now - last_).count() < 0.5) return;
  } else if (tenths <= tenths_shown_) {
    return;
  }
  tenths_shown_ = tenths;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double done = t - t_start_;
  const double speed = wall > 0 ? done / wall : 0.0;
  char text[200];
  if (open_ended_)
    std::snprintf(
        text, sizeof text,
        "%s t = %.3f s (until at rest, at most %.3g s) | %.3g particle-steps/s | sim/wall "
        "%.3g",
        label_.c_str(), t, t_end_, rate, speed);
  else
    std::snprintf(text, sizeof text,
                  "%s t = %.3f/%.3f s | %.3g particle-steps/s | sim/wall %.3g | ETA %.0f s",
                  label_.c_str(), t, t_end_, rate, speed,
                  done > 0 ? wall * (t_end_ - t) / done : 0.0);
  std::fprintf(stderr, tty_ ? "\r%s   " : "%s\n", text);
  std::fflush(stderr);
}

void ProgressLine::update_steps(double t, std::int64_t step, std::size_t particles) {
  if (step_start_ < 0) step_start_ = step;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  update(t, wall > 0
                ? static_cast<double>(particles) * static_cast<double>(step - step_start_) / wall
                : 0.0);
}

void ProgressLine::finish() {
  if (!enabled_ || !tty_) return;
  std::fprintf(stderr, "\n");
}

}  // namespace app
