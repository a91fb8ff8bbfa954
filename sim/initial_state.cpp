// A bed given particle by particle (see initial_state.h).
#include "sim/initial_state.h"

#include "sim/angles.h"
#include "sim/checkpoint.h"
#include "sim/particles/dem.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace sim {
namespace {

constexpr std::size_t kMostProblemsListed = 20;

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& line : lines) out += (out.empty() ? "" : "\n") + line;
  return out;
}

// Collects problems, listing at most kMostProblemsListed and counting the rest.
class Problems {
 public:
  explicit Problems(std::string source) : source_(std::move(source)) {}
  void add(const std::string& message) {
    if (list_.size() < kMostProblemsListed) {
      list_.push_back(source_ + ": " + message);
    } else {
      ++more_;
    }
  }
  void add_row(std::size_t row, const std::string& message) {
    add("row " + std::to_string(row) + ": " + message);
  }
  void throw_if_any() {
    if (list_.empty()) return;
    if (more_ > 0) list_.push_back(source_ + ": ... and " + std::to_string(more_) + " more");
    throw InitialStateError(std::move(list_));
  }

 private:
  std::string source_;
  std::vector<std::string> list_;
  std::size_t more_ = 0;
};

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  for (std::size_t begin = 0;;) {
    const std::size_t comma = line.find(',', begin);
    std::string_view cell =
        line.substr(begin, comma == std::string_view::npos ? line.npos : comma - begin);
    while (!cell.empty() && (cell.front() == ' ' || cell.front() == '\t')) cell.remove_prefix(1);
    while (!cell.empty() && (cell.back() == ' ' || cell.back() == '\t' || cell.back() == '\r'))
      cell.remove_suffix(1);
    out.push_back(cell);
    if (comma == std::string_view::npos) return out;
    begin = comma + 1;
  }
}

// Per-particle checks against the case: finite, the case's radius, inside the column.
void check_rows(const ParticleTable& t, const Case& setup, Problems& problems) {
  const double d = setup.particles.diameter, r0 = 0.5 * d, slack = kMostInitialOverlap * d;
  const double lx = setup.column.depth, ly = setup.column.width, lz = setup.column.height;
  if (t.size() != static_cast<std::size_t>(setup.particles.count))
    problems.add("holds " + std::to_string(t.size()) + " particles, the case " +
                 std::to_string(setup.particles.count) +
                 "; set particles.count = " + std::to_string(t.size()));
  std::vector<std::size_t> row_of_id(t.size(), 0);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::size_t row = t.row[i];
    const double values[] = {t.x[i],  t.y[i],  t.z[i],  t.vx[i], t.vy[i],
                             t.vz[i], t.wx[i], t.wy[i], t.wz[i], t.radius[i]};
    if (!std::all_of(std::begin(values), std::end(values),
                     [](double v) { return std::isfinite(v); })) {
      problems.add_row(row, "a value is not finite (NaN or infinite)");
      continue;
    }
    if (std::fabs(t.radius[i] - r0) > 1e-6 * r0)
      problems.add_row(row, "radius " + number(t.radius[i]) + " m is not the case's " + number(r0) +
                                " m (particles.diameter = " + number(d) +
                                " m); set particles.diameter to twice the file's radius");
    const double r = t.radius[i];
    if (t.x[i] - r < -slack || t.x[i] + r > lx + slack || t.y[i] - r < -slack ||
        t.y[i] + r > ly + slack || t.z[i] - r < -slack || t.z[i] + r > lz + slack)
      problems.add_row(row, "particle at (" + number(t.x[i]) + ", " + number(t.y[i]) + ", " +
                                number(t.z[i]) + ") m lies outside the column (" + number(lx) +
                                " x " + number(ly) + " x " + number(lz) +
                                " m, depth x width x height); check the column's size");
    if (t.id[i] < 0 || t.id[i] >= static_cast<std::int64_t>(t.size())) {
      problems.add_row(row, "id " + std::to_string(t.id[i]) + " is outside 0.." +
                                std::to_string(t.size() - 1) + " (ids number the particles)");
    } else if (row_of_id[static_cast<std::size_t>(t.id[i])] != 0) {
      problems.add_row(row, "id " + std::to_string(t.id[i]) + " is also on row " +
                                std::to_string(row_of_id[static_cast<std::size_t>(t.id[i])]));
    } else {
      row_of_id[static_cast<std::size_t>(t.id[i])] = row;
    }
  }
}

// Pairs that overlap by more than kMostInitialOverlap of a diameter, found through the list.
void check_overlaps(const State& s, const std::map<std::int64_t, std::size_t>& row_of_id,
                    double diameter, Problems& problems) {
  const Particles& p = s.particles;
  const NeighborList& nl = s.neighbors;
  for (std::size_t k = 0; k < nl.pairs(); ++k) {
    const std::uint32_t i = nl.owner[k], j = nl.partner[k];
    const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
    const double overlap = p.radius[i] + p.radius[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
    if (overlap > kMostInitialOverlap * diameter)
      problems.add_row(row_of_id.at(p.id[i]),
                       "overlaps the particle of row " + std::to_string(row_of_id.at(p.id[j])) +
                           " by " + number(overlap / diameter) + " of a diameter (at most " +
                           number(kMostInitialOverlap) + "); separate them or start from a pour");
  }
}

// Forces at the placed positions (the list carried over or fresh), so that step() can start.
void evaluate_forces(State& s) {
  rebuild_neighbor_list(s.particles, s.neighbors, s.box, s.skin, s.threads);
  const Vec3 g = gravity_vector(s.controls.angle_deg, s.g0);
  s.contact_stats = compute_pair_forces(s.particles, s.neighbors, s.law, s.dt, s.threads);
  gather_forces_and_kick(s.particles, s.neighbors, s.law, s.box, g, s.dt, false, s.threads,
                         s.contact_stats);
}

}  // namespace

InitialStateError::InitialStateError(std::vector<std::string> problems)
    : std::runtime_error(join(problems)), problems_(std::move(problems)) {}

ParticleTable read_particles_csv(const std::filesystem::path& file) {
  const std::string source = file.string();
  // 5 million particles of 12 columns fit in 1 GB of text.
  constexpr std::uintmax_t kLargestCsv = std::uintmax_t{1} << 30;
  std::error_code file_error;
  if (std::filesystem::exists(file, file_error) &&
      !std::filesystem::is_regular_file(file, file_error))
    throw InitialStateError({source + ": not a regular file (a device, a pipe or a folder)"});
  if (std::filesystem::file_size(file, file_error) > kLargestCsv && !file_error)
    throw InitialStateError({source + ": larger than 1 GB; a particle file of 5 million "
                                      "particles is smaller"});
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InitialStateError({source + ": cannot open the particle file"});
  ParticleTable t;
  t.source = source;
  std::string line;
  if (!std::getline(in, line))
    throw InitialStateError({source + ": empty; expected a header row naming the columns id, "
                                      "group, x, y, z, vx, vy, vz, wx, wy, wz, radius"});
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a UTF-8 byte-order mark
  const std::vector<std::string_view> header = split(line);
  static const char* const kColumns[] = {"id", "group", "x",  "y",  "z",  "vx",
                                         "vy", "vz",    "wx", "wy", "wz", "radius"};
  static const char* const kUnits[] = {"-",   "-",   "m",     "m",     "m",     "m/s",
                                       "m/s", "m/s", "rad/s", "rad/s", "rad/s", "m"};
  std::vector<std::size_t> column;
  Problems problems(source);
  // A column is named alone or with its unit, "x" or "x [m]" (as fluidbed writes them); another
  // unit ("x [mm]") is refused, not read as metres.
  const auto name_of = [](std::string_view cell) {
    const std::size_t bracket = cell.find(" [");
    return bracket == std::string_view::npos ? cell : cell.substr(0, bracket);
  };
  for (std::size_t c = 0; c < std::size(kColumns); ++c) {
    const std::string_view name = kColumns[c];
    std::vector<std::size_t> found;
    for (std::size_t h = 0; h < header.size(); ++h)
      if (name_of(header[h]) == name) found.push_back(h);
    if (found.empty()) {
      problems.add("the header has no column '" + std::string(name) +
                   "'; expected id, group, x, y, z, vx, vy, vz, wx, wy, wz, radius");
      continue;
    }
    if (found.size() > 1) {
      problems.add("the header names column '" + std::string(name) + "' " +
                   std::to_string(found.size()) + " times (columns " +
                   std::to_string(found[0] + 1) + " and " + std::to_string(found[1] + 1) +
                   "); keep one");
      continue;
    }
    const std::string_view cell = header[found[0]];
    if (cell != name) {
      const std::string unit(cell.substr(name.size()));
      const std::string want = std::string(" [") + kUnits[c] + "]";
      if (unit != want)
        problems.add("column '" + std::string(cell) + "': FluidBed reads " + std::string(name) +
                     " in " + kUnits[c] + "; convert the column to " + kUnits[c] +
                     " and name it '" + std::string(name) + want + "' (or '" + std::string(name) +
                     "')");
    }
    column.push_back(found[0]);
  }
  problems.throw_if_any();
  std::vector<double>* targets[] = {&t.x,  &t.y,  &t.z,  &t.vx, &t.vy,
                                    &t.vz, &t.wx, &t.wy, &t.wz, &t.radius};
  for (std::size_t row = 2; std::getline(in, line); ++row) {
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string_view> cells = split(line);
    if (cells.size() != header.size()) {
      problems.add_row(row, std::to_string(cells.size()) + " values, the header names " +
                                std::to_string(header.size()));
      continue;
    }
    double values[12];
    bool ok = true;
    for (std::size_t c = 0; c < 12; ++c) {
      const std::string_view cell = cells[column[c]];
      const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), values[c]);
      if (error != std::errc() || end != cell.data() + cell.size()) {
        problems.add_row(row, "column '" + std::string(kColumns[c]) + "': '" +
                                  std::string(cell.substr(0, 40)) + "' is not a number");
        ok = false;
        break;
      }
    }
    if (!ok) continue;
    if (values[0] != std::floor(values[0]) || values[1] != std::floor(values[1])) {
      problems.add_row(row, "id and group must be whole numbers");
      continue;
    }
    // Beyond these the casts below are undefined (an id must be below the particle count anyway).
    if (!(std::fabs(values[0]) <= 9.0e15) || !(std::fabs(values[1]) <= 2147483647.0)) {
      problems.add_row(row, "id " + number(values[0]) + " or group " + number(values[1]) +
                                " is out of range (ids number the particles 0, 1, ...; groups "
                                "are small integers)");
      continue;
    }
    t.id.push_back(static_cast<std::int64_t>(values[0]));
    t.group.push_back(static_cast<std::int32_t>(values[1]));
    for (std::size_t c = 0; c < 10; ++c) targets[c]->push_back(values[c + 2]);
    t.row.push_back(row);
  }
  problems.throw_if_any();
  if (t.size() == 0) throw InitialStateError({source + ": holds no particles"});
  return t;
}

namespace {
// The table's particles into the state, every check done; the forces are not evaluated yet.
void place_checked(State& s, const Case& setup, const ParticleTable& t) {
  Problems problems(t.source);
  check_rows(t, setup, problems);
  problems.throw_if_any();
  Particles& p = s.particles;
  p.resize(t.size());
  const double mass = setup.particles.density * kPi * std::pow(setup.particles.diameter, 3) / 6;
  std::map<std::int64_t, std::size_t> row_of_id;
  for (std::size_t i = 0; i < t.size(); ++i) {
    p.id[i] = t.id[i];
    p.group[i] = t.group[i];
    p.x[i] = t.x[i], p.y[i] = t.y[i], p.z[i] = t.z[i];
    p.vx[i] = t.vx[i], p.vy[i] = t.vy[i], p.vz[i] = t.vz[i];
    p.wx[i] = t.wx[i], p.wy[i] = t.wy[i], p.wz[i] = t.wz[i];
    p.radius[i] = t.radius[i];
    p.inv_mass[i] = 1.0 / mass;
    p.inv_inertia[i] = 1.0 / (0.4 * mass * t.radius[i] * t.radius[i]);
    row_of_id[t.id[i]] = t.row[i];
  }
  p.uniform_inv_mass = 1.0 / mass;
  s.neighbors = NeighborList{};
  rebuild_neighbor_list(p, s.neighbors, s.box, s.skin, s.threads);
  check_overlaps(s, row_of_id, setup.particles.diameter, problems);
  problems.throw_if_any();
}
}  // namespace

ParticleTable particle_table(const State& s, const std::string& source) {
  ParticleTable t;
  const Particles& p = s.particles;
  t.id = p.id;
  t.group = p.group;
  t.x = p.x, t.y = p.y, t.z = p.z, t.vx = p.vx, t.vy = p.vy, t.vz = p.vz;
  t.wx = p.wx, t.wy = p.wy, t.wz = p.wz, t.radius = p.radius;
  for (std::size_t i = 0; i < p.size(); ++i) t.row.push_back(i + 1);
  t.source = source;
  return t;
}

void place_particles(State& s, const Case& setup, const ParticleTable& t) {
  place_checked(s, setup, t);
  evaluate_forces(s);
}

void place_from_file(State& s, const Case& setup, const std::filesystem::path& file) {
  if (file.extension() != ".fbck") {
    place_particles(s, setup, read_particles_csv(file));
    return;
  }
  State saved;
  CheckpointExtras extras;
  try {
    read_checkpoint(file, saved, extras);
  } catch (const CheckpointError& error) {
    throw InitialStateError({error.what()});
  }
  // The same checks as a table; then the particles keep their springs and wall histories.
  ParticleTable t;
  t.source = file.string();
  const Particles& q = saved.particles;
  t.id = q.id;
  t.group = q.group;
  t.x = q.x, t.y = q.y, t.z = q.z, t.vx = q.vx, t.vy = q.vy, t.vz = q.vz;
  t.wx = q.wx, t.wy = q.wy, t.wz = q.wz, t.radius = q.radius;
  for (std::size_t i = 0; i < q.size(); ++i) t.row.push_back(i + 1);  // rows count from 1
  place_checked(s, setup, t);
  s.particles.wall_history = q.wall_history;
  s.particles.wall_touch = q.wall_touch;
  // The saved list (in the saved order) carries its springs into a list for this case's box.
  s.particles.x = q.x, s.particles.y = q.y, s.particles.z = q.z;
  s.particles.vx = q.vx, s.particles.vy = q.vy, s.particles.vz = q.vz;
  s.particles.wx = q.wx, s.particles.wy = q.wy, s.particles.wz = q.wz;
  s.particles.id = q.id, s.particles.group = q.group;
  s.neighbors = saved.neighbors;
  evaluate_forces(s);
}

}  // namespace sim
