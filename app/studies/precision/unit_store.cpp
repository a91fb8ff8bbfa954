// The study's finished units on disk (see unit_store.h).
#include "app/studies/precision/unit_store.h"

#include "app/run/json_members.h"
#include "app/run/output_files.h"
#include "app/studies/experiments/report.h"
#include "app/studies/interrupted.h"
#include "app/studies/precision/results.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#if defined(__x86_64__) && defined(__GLIBCXX__)
static_assert(sizeof(sim::ParticleTable) == 344,
              "a member was added to sim::ParticleTable: send it in to_json / from_json below");
#endif

namespace sim {

FLUIDBED_JSON_MEMBERS(ParticleTable, id, group, x, y, z, vx, vy, vz, wx, wy, wz, radius, row,
                      source)

}  // namespace sim

namespace app::precision {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double number_or_nan(const nlohmann::json& v) { return v.is_null() ? kNaN : v.get<double>(); }

}  // namespace

nlohmann::json unit_json(const UnitResult& u) {
  nlohmann::json q;
  for (const QuantityDef& d : quantities()) q[d.key] = detail::finite_or_null(u.q.*d.field);
  q["umf_se"] = detail::finite_or_null(u.q.umf_se);
  q["plateau_se"] = detail::finite_or_null(u.q.plateau_se);
  nlohmann::json sweep = nlohmann::json::array();  // [U m/s, dP Pa, its standard error Pa]
  for (const sim::PressureLevel& l : u.sweep)
    sweep.push_back({detail::finite_or_null(l.u), detail::finite_or_null(l.dp),
                     detail::finite_or_null(l.dp_se)});
  return {{"quantities", q},
          {"sweep", sweep},
          {"settled", u.settled},
          {"error", u.error},
          {"settle_wall", u.cost.settle_wall},
          {"settle_sim", u.cost.settle_sim},
          {"gas_wall", u.cost.gas_wall},
          {"gas_sim", u.cost.gas_sim},
          {"particle_steps", u.cost.particle_steps}};
}

UnitResult unit_from_json(const nlohmann::json& j) {
  UnitResult u;
  const nlohmann::json& q = j.at("quantities");
  for (const QuantityDef& d : quantities()) u.q.*d.field = number_or_nan(q.at(d.key));
  u.q.umf_se = number_or_nan(q.at("umf_se"));
  u.q.plateau_se = number_or_nan(q.at("plateau_se"));
  u.settled = j.at("settled").get<bool>();
  u.error = j.at("error").get<std::string>();
  u.cost.settle_wall = j.at("settle_wall").get<double>();
  u.cost.settle_sim = j.at("settle_sim").get<double>();
  u.cost.gas_wall = j.at("gas_wall").get<double>();
  u.cost.gas_sim = j.at("gas_sim").get<double>();
  u.cost.particle_steps = j.at("particle_steps").get<double>();
  if (j.contains("sweep"))  // units stored before the sweep was kept have none
    for (const nlohmann::json& l : j.at("sweep"))
      u.sweep.push_back({number_or_nan(l.at(0)), number_or_nan(l.at(1)), number_or_nan(l.at(2))});
  return u;
}

void to_json(nlohmann::json& j, const UnitResult& u) { j = unit_json(u); }
void from_json(const nlohmann::json& j, UnitResult& u) { u = unit_from_json(j); }

std::string settings_hash(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

std::filesystem::path unit_file(const std::filesystem::path& dir, int unit, int pouring) {
  char name[48];
  std::snprintf(name, sizeof name, "u%d_p%d.json", unit, pouring);
  return dir / "units" / name;
}

void save_unit(const std::filesystem::path& dir, int unit, int pouring, const std::string& hash,
               const UnitResult& u) {
  const std::filesystem::path file = unit_file(dir, unit, pouring);
  nlohmann::json j = {{"settings_hash", hash}, {"result", unit_json(u)}};
  try {
    std::filesystem::create_directories(file.parent_path());
    write_file_atomic(file, j.dump(1) + "\n");
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": cannot save the finished unit (" + e.what() +
                             "); free space or give another --out, then rerun with --resume");
  }
}

std::optional<UnitResult> load_unit(const std::filesystem::path& dir, int unit, int pouring,
                                    const std::string& hash) {
  const std::filesystem::path file = unit_file(dir, unit, pouring);
  std::ifstream in(file);
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("settings_hash").get<std::string>() != hash) return std::nullopt;
    UnitResult u = unit_from_json(j.at("result"));
    // Earlier builds kept a unit a stop had cut short; it holds no result.
    if (is_interruption(u.error)) {
      std::fprintf(stderr, "precision: %s: was stopped before it finished; running it again\n",
                   file.string().c_str());
      return std::nullopt;
    }
    return u;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "precision: %s: unreadable (%s); running that unit again\n",
                 file.string().c_str(), e.what());
    return std::nullopt;
  }
}

}  // namespace app::precision
