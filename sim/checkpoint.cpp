// Checkpoints (see checkpoint.h): one list of the State's fields (state_fields) serves writing and
// reading, so a field cannot be written and forgotten on the way back.
#include "sim/checkpoint.h"

#include "sim/state_check.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string_view>
#include <type_traits>
#include <vector>

namespace sim {
namespace {

constexpr char kMagic[8] = {'F', 'B', 'C', 'K', 'P', 'T', '\r', '\n'};
constexpr std::size_t kHeaderSize = 8 + 4 + 8 + 8;

template <class T>
constexpr char tag_of() {
  if constexpr (std::is_same_v<T, double>) return 'd';
  if constexpr (std::is_same_v<T, std::int64_t>) return 'l';
  if constexpr (std::is_same_v<T, std::uint64_t>) return 'L';
  if constexpr (std::is_same_v<T, std::int32_t>) return 'i';
  if constexpr (std::is_same_v<T, std::uint32_t>) return 'u';
  if constexpr (std::is_same_v<T, std::uint8_t>) return 'b';
  if constexpr (std::is_same_v<T, char>) return 's';
  static_assert(sizeof(T) > 0, "a checkpoint field of this type needs a tag");
  return '?';
}

template <class T>
void append(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

// Appends named records to a payload.
class Writer {
 public:
  std::string payload;

  template <class T>
  void array(std::string_view name, const T* data, std::size_t count) {
    append(payload, static_cast<std::uint32_t>(name.size()));
    payload.append(name);
    payload.push_back(tag_of<T>());
    append(payload, static_cast<std::uint64_t>(count));
    payload.append(reinterpret_cast<const char*>(data), count * sizeof(T));
  }
  template <class T>
  void field(std::string_view name, const std::vector<T>& values) {
    array(name, values.data(), values.size());
  }
  void field(std::string_view name, const std::string& text) {
    array(name, text.data(), text.size());
  }
  void field(std::string_view name, const bool& flag) {
    const std::uint8_t byte = flag ? 1 : 0;
    array(name, &byte, 1);
  }
  void field(std::string_view name, const int& value) {
    const auto wide = static_cast<std::int64_t>(value);
    array(name, &wide, 1);
  }
  template <class T>
  requires std::is_arithmetic_v<T>
  void field(std::string_view name, const T& value) { array(name, &value, 1); }
  // A record that files of this version may lack (the reader then keeps the value it had).
  template <class T>
  void optional(std::string_view name, const T& value) {
    field(name, value);
  }
};

// Finds named records in a payload and copies them out, checking type and size.
class Reader {
 public:
  Reader(std::string payload, std::string file) : payload_(std::move(payload)), file_(file) {
    std::size_t at = 0;
    const auto need = [&](std::size_t bytes) {
      if (payload_.size() - at < bytes) fail("a record runs past the end of the file");
    };
    while (at < payload_.size()) {
      std::uint32_t name_size = 0;
      need(sizeof name_size);
      std::memcpy(&name_size, payload_.data() + at, sizeof name_size);
      at += sizeof name_size;
      need(std::size_t{name_size} + 1 + sizeof(std::uint64_t));  // no 32-bit wrap at 2^32 - 1
      std::string name = payload_.substr(at, name_size);
      at += name_size;
      Record r;
      r.tag = payload_[at++];
      std::memcpy(&r.count, payload_.data() + at, sizeof r.count);
      at += sizeof r.count;
      const std::size_t width = width_of(r.tag);
      if (width == 0) fail("record '" + name + "' has an unknown type");
      if (r.count > (payload_.size() - at) / width) fail("record '" + name + "' is cut short");
      r.offset = at;
      at += r.count * width;
      records_[std::move(name)] = r;
    }
  }

  template <class T>
  void field(std::string_view name, std::vector<T>& values) {
    const Record& r = find(name, tag_of<T>());
    values.resize(r.count);
    if (r.count > 0) std::memcpy(values.data(), payload_.data() + r.offset, r.count * sizeof(T));
  }
  void field(std::string_view name, std::string& text) {
    const Record& r = find(name, 's');
    text.assign(payload_.data() + r.offset, r.count);
  }
  void field(std::string_view name, bool& flag) {
    std::uint8_t byte = 0;
    scalar(name, byte);
    flag = byte != 0;
  }
  void field(std::string_view name, int& value) {
    std::int64_t wide = 0;
    scalar(name, wide);
    value = static_cast<int>(wide);
  }
  template <class T>
  requires std::is_arithmetic_v<T>
  void field(std::string_view name, T& value) { scalar(name, value); }
  bool has(std::string_view name) const { return records_.contains(std::string(name)); }
  template <class T>
  void optional(std::string_view name, T& value) {
    if (has(name)) field(name, value);
  }
  // Names with the prefix, in order.
  std::vector<std::string> names_with(std::string_view prefix) const {
    std::vector<std::string> out;
    for (const auto& [name, record] : records_)
      if (name.rfind(prefix, 0) == 0) out.push_back(name);
    return out;
  }

 private:
  struct Record {
    char tag = 0;
    std::uint64_t count = 0;
    std::size_t offset = 0;
  };
  static std::size_t width_of(char tag) {
    switch (tag) {
      case 'd':
      case 'l':
      case 'L':
        return 8;
      case 'i':
      case 'u':
        return 4;
      case 'b':
      case 's':
        return 1;
      default:
        return 0;
    }
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw CheckpointError(file_ + ": " + what + "; the checkpoint is damaged, use an earlier one");
  }
  const Record& find(std::string_view name, char tag) const {
    const auto found = records_.find(std::string(name));
    if (found == records_.end()) fail("record '" + std::string(name) + "' is missing");
    if (found->second.tag != tag) fail("record '" + std::string(name) + "' has the wrong type");
    return found->second;
  }
  template <class T>
  void scalar(std::string_view name, T& value) {
    const Record& r = find(name, tag_of<T>());
    if (r.count != 1) fail("record '" + std::string(name) + "' is not a single value");
    std::memcpy(&value, payload_.data() + r.offset, sizeof(T));
  }

  std::string payload_;
  std::string file_;
  std::map<std::string, Record> records_;
};

// Every field of the State that the next step reads (workspaces and timers are not state).
// The 3-D gas's records (gas.g3), in a file only where the gas is 3-D.
template <class Archive, class G>
void gas3_fields(Archive& a, G& g) {
  a.field("gas.three_d", g.three_d);
  a.field("gas.view_slice", g.view_slice);
  auto& g3 = g.g3;
  auto& grid = g3.grid;
  a.field("gas3.nx", grid.n[0]), a.field("gas3.ny", grid.n[1]), a.field("gas3.nz", grid.n[2]);
  a.field("gas3.dx", grid.h[0]), a.field("gas3.dy", grid.h[1]), a.field("gas3.dz", grid.h[2]);
  a.field("gas3.solid", g3.solid), a.field("gas3.eps", g3.eps);
  a.field("gas3.eps_old", g3.eps_old), a.field("gas3.p", g3.p);
  a.field("gas3.u", g3.vel[0]), a.field("gas3.v", g3.vel[1]), a.field("gas3.w", g3.vel[2]);
  a.field("gas3.ku", g3.k[0]), a.field("gas3.kv", g3.k[1]), a.field("gas3.kw", g3.k[2]);
  a.field("gas3.mu", g3.m[0]), a.field("gas3.mv", g3.m[1]), a.field("gas3.mw", g3.m[2]);
  auto& st = g.stats;
  a.field("gas.stats.momentum_x", st.momentum_x), a.field("gas.stats.drag_x", st.drag_x);
  a.field("gas.stats.drag_on_gas_x", st.drag_on_gas_x);
  a.field("gas.stats.pressure_iterations", st.pressure_iterations);
}

template <class Archive, class S>
void state_fields(Archive& a, S& s) {
  auto& p = s.particles;
  a.field("p.x", p.x), a.field("p.y", p.y), a.field("p.z", p.z);
  a.field("p.vx", p.vx), a.field("p.vy", p.vy), a.field("p.vz", p.vz);
  a.field("p.wx", p.wx), a.field("p.wy", p.wy), a.field("p.wz", p.wz);
  a.field("p.fx", p.fx), a.field("p.fy", p.fy), a.field("p.fz", p.fz);
  a.field("p.tx", p.tx), a.field("p.ty", p.ty), a.field("p.tz", p.tz);
  a.field("p.radius", p.radius), a.field("p.inv_mass", p.inv_mass);
  a.field("p.inv_inertia", p.inv_inertia);
  a.field("p.ext_fx", p.ext_fx), a.field("p.ext_fy", p.ext_fy), a.field("p.ext_fz", p.ext_fz);
  a.field("p.group", p.group), a.field("p.id", p.id);
  a.field("p.wall_history", p.wall_history), a.field("p.wall_touch", p.wall_touch);
  a.field("p.uniform_inv_mass", p.uniform_inv_mass);

  auto& nl = s.neighbors;
  a.field("nl.row_start", nl.row_start), a.field("nl.owner", nl.owner);
  a.field("nl.partner", nl.partner);
  a.field("nl.hx", nl.hx), a.field("nl.hy", nl.hy), a.field("nl.hz", nl.hz);
  a.field("nl.contact", nl.contact);
  a.field("nl.block_reach", nl.block_reach), a.field("nl.block_cover", nl.block_cover);
  a.field("nl.band", nl.band);
  std::vector<std::uint64_t> band_start(nl.band_start.begin(), nl.band_start.end());
  a.field("nl.band_start", band_start);
  if constexpr (!std::is_const_v<S>) nl.band_start.assign(band_start.begin(), band_start.end());
  a.field("nl.x0", nl.x0), a.field("nl.y0", nl.y0), a.field("nl.z0", nl.z0);
  a.field("nl.skin", nl.skin);
  a.field("nl.shift_x", nl.shift_x), a.field("nl.shift_y", nl.shift_y);
  a.field("nl.shift_z", nl.shift_z), a.field("nl.builds", nl.builds);

  auto& law = s.law;
  a.field("law.k_n", law.k_n), a.field("law.k_t", law.k_t);
  a.field("law.c_n_pp", law.c_n_pp), a.field("law.c_t_pp", law.c_t_pp);
  a.field("law.c_n_pw", law.c_n_pw), a.field("law.c_t_pw", law.c_t_pw);
  a.field("law.mu_pp", law.mu_pp), a.field("law.mu_pw", law.mu_pw);
  a.field("law.mu_fb", law.mu_fb), a.field("law.mu_r", law.mu_r);
  a.field("law.clamp_normal", law.clamp_normal);
  // Hertz-Mindlin's constants; a file written before the law had them holds the linear law.
  a.optional("law.hertz", law.hertz);
  a.optional("law.a_pp", law.a_pp), a.optional("law.a_pw", law.a_pw);
  a.optional("law.r_t_pp", law.r_t_pp), a.optional("law.r_t_pw", law.r_t_pw);
  a.optional("law.g_n_pp", law.g_n_pp), a.optional("law.g_t_pp", law.g_t_pp);
  a.optional("law.g_n_pw", law.g_n_pw), a.optional("law.g_t_pw", law.g_t_pw);
  a.field("box.lx", s.box.lx), a.field("box.ly", s.box.ly), a.field("box.lz", s.box.lz);
  a.field("controls.angle_deg", s.controls.angle_deg);
  a.field("controls.inlet_velocity", s.controls.inlet_velocity);
  a.field("g0", s.g0), a.field("dt", s.dt), a.field("time", s.time), a.field("step", s.step);
  a.field("skin", s.skin);
  a.field("stats.pp_contacts", s.contact_stats.pp_contacts);
  a.field("stats.pw_contacts", s.contact_stats.pw_contacts);
  a.field("stats.max_overlap", s.contact_stats.max_overlap);

  a.field("gas_on", s.gas_on), a.field("gas_every", s.gas_every);
  a.field("gas_time0", s.gas_time0), a.field("gas_step0", s.gas_step0);
  if (!s.gas_on) return;
  auto& g = s.gas;
  a.field("gas.ny", g.grid.ny), a.field("gas.nz", g.grid.nz);
  a.field("gas.dy", g.grid.dy), a.field("gas.dz", g.grid.dz), a.field("gas.depth", g.grid.depth);
  auto model = static_cast<std::int32_t>(g.drag.model);
  a.field("gas.drag.model", model);
  if constexpr (!std::is_const_v<S>) g.drag.model = static_cast<DragModel>(model);
  a.field("gas.drag.diameter", g.drag.diameter), a.field("gas.drag.density", g.drag.density);
  a.field("gas.drag.viscosity", g.drag.viscosity);
  a.field("gas.density", g.density), a.field("gas.eps_floor", g.eps_floor);
  a.field("gas.solid", g.solid), a.field("gas.eps", g.eps), a.field("gas.eps_old", g.eps_old);
  a.field("gas.p", g.p), a.field("gas.v", g.v), a.field("gas.w", g.w);
  a.field("gas.kv", g.kv), a.field("gas.mv", g.mv), a.field("gas.kw", g.kw);
  a.field("gas.mw", g.mw);
  a.field("gas.band_solver", g.band_solver), a.field("gas.started", g.started);
  auto& st = g.stats;
  a.field("gas.stats.pressure_drop", st.pressure_drop);
  a.field("gas.stats.eps_mean", st.eps_mean), a.field("gas.stats.eps_min", st.eps_min);
  a.field("gas.stats.floor_cells", st.floor_cells);
  a.field("gas.stats.floor_events", st.floor_events);
  a.field("gas.stats.mass_residual", st.mass_residual);
  a.field("gas.stats.momentum_y", st.momentum_y), a.field("gas.stats.momentum_z", st.momentum_z);
  a.field("gas.stats.drag_y", st.drag_y), a.field("gas.stats.drag_z", st.drag_z);
  a.field("gas.stats.drag_on_gas_y", st.drag_on_gas_y);
  a.field("gas.stats.drag_on_gas_z", st.drag_on_gas_z);
  a.field("gas.stats.steps", st.steps);
  if constexpr (std::is_const_v<S>) {
    if (g.three_d) gas3_fields(a, g);
  } else if (a.has("gas.three_d")) {
    gas3_fields(a, g);
  }
  // The inlet schedule as [t0, u0, t1, u1, ...].
  std::vector<double> schedule;
  for (const InletPoint& point : s.inlet_schedule)
    schedule.insert(schedule.end(), {point.t, point.u});
  a.field("inlet.schedule", schedule);
  if constexpr (!std::is_const_v<S>) {
    s.inlet_schedule.clear();
    for (std::size_t i = 0; i + 1 < schedule.size(); i += 2)
      s.inlet_schedule.push_back({schedule[i], schedule[i + 1]});
  }
}

// A checkpoint is at most this large: 5 million particles with their pairs and a fine gas grid
// fit in a few GB.
constexpr std::uint64_t kMaxPayload = std::uint64_t{16} << 30;

// The payload of a checkpoint file, its header checked before the payload is read: a regular
// file (not a device or a pipe), the magic, the version, a length that the file's size matches
// and that is below kMaxPayload, then the checksum.
std::string checked_payload(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code error;
  const auto status = std::filesystem::status(file, error);
  if (error || !std::filesystem::exists(status))
    throw CheckpointError(name + ": cannot open the checkpoint");
  if (!std::filesystem::is_regular_file(status))
    throw CheckpointError(name +
                          ": not a regular file (a device, a pipe or a folder); a "
                          "checkpoint is a .fbck file");
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  std::ifstream in(file, std::ios::binary);
  if (error || !in) throw CheckpointError(name + ": cannot open the checkpoint");
  char header[kHeaderSize];
  if (size < kHeaderSize || !in.read(header, kHeaderSize) ||
      std::memcmp(header, kMagic, sizeof kMagic) != 0)
    throw CheckpointError(name + ": not a FluidBed checkpoint (.fbck)");
  std::uint32_t version = 0;
  std::uint64_t length = 0, checksum = 0;
  std::memcpy(&version, header + 8, 4);
  std::memcpy(&length, header + 12, 8);
  std::memcpy(&checksum, header + 20, 8);
  if (version != kCheckpointVersion)
    throw CheckpointError(name + ": checkpoint format version " + std::to_string(version) +
                          ", this FluidBed reads version " + std::to_string(kCheckpointVersion) +
                          "; resume it with the FluidBed that wrote it");
  if (size - kHeaderSize != length)
    throw CheckpointError(name + ": the checkpoint is cut short or too long (" +
                          std::to_string(size - kHeaderSize) + " of " + std::to_string(length) +
                          " bytes); use an earlier one");
  if (length > kMaxPayload)
    throw CheckpointError(name + ": a checkpoint of " + std::to_string(length) +
                          " bytes is larger than any run writes (" + std::to_string(kMaxPayload) +
                          "); use an earlier one");
  // The checksum over the file in chunks first: a damaged or crafted file is refused before the
  // payload is allocated.
  std::uint64_t sum = checkpoint_checksum({});
  std::vector<char> chunk(1 << 20);
  for (std::uint64_t left = length; left > 0;) {
    const auto part = static_cast<std::streamsize>(std::min<std::uint64_t>(left, chunk.size()));
    if (!in.read(chunk.data(), part)) throw CheckpointError(name + ": cannot read the checkpoint");
    sum = checkpoint_checksum({chunk.data(), static_cast<std::size_t>(part)}, sum);
    left -= static_cast<std::uint64_t>(part);
  }
  if (sum != checksum)
    throw CheckpointError(name +
                          ": the checkpoint's checksum does not match (the file was "
                          "altered or damaged); use an earlier one");
  std::string payload(length, '\0');
  in.seekg(kHeaderSize);
  if (!in.read(payload.data(), static_cast<std::streamsize>(length)))
    throw CheckpointError(name + ": cannot read the checkpoint");
  return payload;
}

// The caller's extras: the case, then its named numbers and texts ("number.NAME", "text.NAME").
void extras_fields(Writer& w, const CheckpointExtras& extras) {
  w.field("case_toml", extras.case_toml);
  for (const auto& [name, value] : extras.numbers) w.field("number." + name, value);
  for (const auto& [name, text] : extras.texts) w.field("text." + name, text);
}

void extras_fields(Reader& r, CheckpointExtras& extras) {
  r.field("case_toml", extras.case_toml);
  for (const std::string& name : r.names_with("number."))
    r.field(name, extras.numbers[name.substr(7)]);
  for (const std::string& name : r.names_with("text.")) r.field(name, extras.texts[name.substr(5)]);
}

}  // namespace

std::uint64_t checkpoint_checksum(std::string_view bytes, std::uint64_t h) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

void write_checkpoint(const std::filesystem::path& file, const State& state,
                      const CheckpointExtras& extras) {
  Writer w;
  extras_fields(w, extras);
  state_fields(w, state);
  std::string header(kMagic, sizeof kMagic);
  append(header, kCheckpointVersion);
  append(header, static_cast<std::uint64_t>(w.payload.size()));
  append(header, checkpoint_checksum(w.payload));

  std::filesystem::path temporary = file;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (out) out.write(header.data(), static_cast<std::streamsize>(header.size()));
    if (out) out.write(w.payload.data(), static_cast<std::streamsize>(w.payload.size()));
    if (out) out.flush();
    if (!out) {
      const std::string cause = errno != 0 ? std::strerror(errno) : "write failed";
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw CheckpointError(temporary.string() + ": cannot write the checkpoint (" + cause +
                            "); free space or choose another output folder");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw CheckpointError(file.string() + ": cannot rename the checkpoint into place (" +
                          error.message() + ")");
  }
}

CheckpointExtras read_checkpoint_extras(const std::filesystem::path& file) {
  Reader r(checked_payload(file), file.string());
  CheckpointExtras extras;
  extras_fields(r, extras);
  return extras;
}

void read_checkpoint(const std::filesystem::path& file, State& state, CheckpointExtras& extras) {
  Reader r(checked_payload(file), file.string());
  extras_fields(r, extras);
  State loaded;
  r.field("gas_on", loaded.gas_on);
  state_fields(r, loaded);
  if (const std::string problem = state_problem(loaded); !problem.empty())
    throw CheckpointError(file.string() + ": " + problem +
                          "; the checkpoint is damaged, use an earlier one");
  if (loaded.gas_on) {
    // The predictor's workspaces hold zeros on the boundary faces, which no step writes.
    const auto ny = static_cast<std::size_t>(loaded.gas.grid.ny);
    const auto nz = static_cast<std::size_t>(loaded.gas.grid.nz);
    const std::size_t nv = (ny + 1) * nz, nw = ny * (nz + 1);
    auto& work = loaded.gas.work;
    for (auto* a : {&work.v_hat, &work.dv, &work.gpy}) a->assign(nv, 0.0);
    for (auto* a : {&work.w_hat, &work.dw, &work.gpz}) a->assign(nw, 0.0);
    Gas3& g3 = loaded.gas.g3;
    for (int a = 0; a < 3 && loaded.gas.three_d; ++a)
      for (auto* v : {&g3.work.hat[a], &g3.work.dcoef[a], &g3.work.gp[a]})
        v->assign(g3.grid.faces(a), 0.0);
  }
  loaded.neighbors.uniform_radius = common_radius(loaded.particles);  // derived, not stored
  loaded.threads = state.threads > 0 ? state.threads : 1;
  loaded.timers = state.timers;
  state = std::move(loaded);
}

}  // namespace sim
