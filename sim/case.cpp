// Case files: TOML text -> a validated sim::Case (every problem reported in one pass), the derived
// numbers of docs/model.md section 2 (contact, time step) and sections 3 and 6 (gas grid, u_mf,
// terminal velocity), the inlet's U(t), and a readable report of the derived numbers. The keys
// themselves are declared once, in sim/case/parameters.cpp; the rules between them are in
// sim/case/validate.cpp.
#include "sim/case.h"

#include "sim/angles.h"
#include "sim/case/contact_numbers.h"
#include "sim/case/format.h"
#include "sim/case/names.h"
#include "sim/case/parameter_table.h"
#include "sim/case/reader.h"
#include "sim/case/validate.h"
#include "sim/correlations.h"
#include "sim/fidelity.h"
#include "sim/hertz.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <sstream>

namespace sim {
namespace {

using namespace casefile;

constexpr double kSettledSolidFraction = 0.60;  // solid fraction of the settled bed, -
constexpr double kEpsMf = 0.45;  // void fraction at minimum fluidization (docs/model.md section 6)

// --- load_case ---

// How deep a TOML text goes, outside strings and comments: the deepest nesting of [ ] and { }
// and the most parts of one dotted key (`a.b.c = 1`, `[a.b.c]`), each with its line. A case file
// nests two or three deep (a schedule: an array of pairs) and its keys have two parts. toml++
// refuses values nested over 256 deep itself; its parser and the tables it builds recurse once per
// key part, so a key of 40,000 parts overflows the stack (SIGSEGV) before it says anything.
constexpr int kMaxNesting = 32;
constexpr int kMaxKeyParts = 16;
struct TextDepth {
  int nesting = 0, nesting_line = 1;
  int key_parts = 0, key_line = 1;
};
TextDepth depth_of(std::string_view text) {
  TextDepth d;
  int depth = 0, line = 1, dots = 0;  // dots: in the current run of key characters
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '.') {
      if (++dots + 1 > d.key_parts) d.key_parts = dots + 1, d.key_line = line;
      continue;
    }
    // Key characters, blanks and quoted parts continue a dotted key; anything else ends it (a
    // float's one dot, 0.15, counts as a key of two parts: below the limit).
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == ' ' ||
          c == '\t' || c == '"' || c == '\''))
      dots = 0;
    if (c == '\n') {
      ++line;
    } else if (c == '#') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      const bool multi = text.substr(i, 3) == std::string(3, c);
      const std::string close = multi ? std::string(3, c) : std::string(1, c);
      std::size_t j = i + close.size();
      while (j < text.size() && text.compare(j, close.size(), close) != 0) {
        if (text[j] == '\n') {
          if (!multi) break;  // an unclosed one-line string: the parser says so
          ++line;
        }
        j += (c == '"' && text[j] == '\\') ? 2 : 1;
      }
      i = std::min(text.size(), j + close.size()) - 1;
    } else if (c == '[' || c == '{') {
      if (++depth > d.nesting) d.nesting = depth, d.nesting_line = line;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return d;
}

Case load_text(const std::string& text, const std::string& source,
               const std::vector<std::string>& overrides) {
  std::vector<std::string> problems;
  const TextDepth depth = depth_of(text);
  if (depth.nesting > kMaxNesting)
    throw CaseError({"case file: line " + std::to_string(depth.nesting_line) +
                     ": arrays and tables nested " + std::to_string(depth.nesting) +
                     " deep (at most " + std::to_string(kMaxNesting) +
                     "); a case file nests two or three deep"});
  if (depth.key_parts > kMaxKeyParts)
    throw CaseError({"case file: line " + std::to_string(depth.key_line) + ": a key of " +
                     std::to_string(depth.key_parts) + " dotted parts (at most " +
                     std::to_string(kMaxKeyParts) + "); a case key is section.key"});
  for (const std::string& o : overrides) {
    const TextDepth od = depth_of(o);
    if (od.nesting > kMaxNesting || od.key_parts > kMaxKeyParts)
      throw CaseError({"override " + o.substr(0, 40) + "...: nested more than " +
                       std::to_string(kMaxNesting) + " deep or a key of more than " +
                       std::to_string(kMaxKeyParts) + " parts"});
  }
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(source));
  } catch (const toml::parse_error& error) {
    problems.push_back("case file: line " + std::to_string(error.source().begin.line) +
                       ", column " + std::to_string(error.source().begin.column) + ": " +
                       std::string(error.description()));
  }
  const bool parsed = problems.empty();
  apply_overrides(root, overrides, alternative_of, problems);
  if (!parsed) throw CaseError(std::move(problems));

  Case setup;
  setup.source = source;
  CaseReader in(root);
  in.check_names(known_sections());
  read_values(in, setup);
  // particles.from and experiment.ladder_bed are relative to the case file's folder.
  for (std::string* path : {&setup.particles.from, &setup.experiment.ladder_bed}) {
    if (path->empty() || source == "<string>") continue;
    const std::filesystem::path p(*path);
    if (p.is_relative())
      *path = std::filesystem::absolute(std::filesystem::path(source).parent_path() / p)
                  .lexically_normal()
                  .string();
  }
  validate(in, setup);
  problems.insert(problems.end(), in.problems.begin(), in.problems.end());
  if (!problems.empty()) throw CaseError(std::move(problems));
  derive(setup);
  setup.warnings = std::move(in.warnings);
  return setup;
}

// The u_mf correlations live in sim/correlations.cpp (ergun_umf, wen_yu_umf); derive() also runs on
// cases that failed validation, where they refuse the inputs: the Derived value is then 0.
template <class Correlation>
double umf_or_zero(Correlation correlation) {
  try {
    return correlation();
  } catch (const std::invalid_argument&) {
    return 0;
  }
}

// C_D Re of a single sphere: Schiller-Naumann up to Re = 1000, the constant `newton` above
// (docs/model.md section 3). Written as C_D Re so that Re = 0 is harmless.
double drag_coefficient_times_re(double re, double newton) {
  return re <= 1000 ? 24 * (1 + 0.15 * std::pow(re, 0.687)) : newton * re;
}

// Terminal velocity of a single sphere in still gas: the drag 0.5 C_D rho_g (pi d^2/4) U^2 =
// (pi/8) mu d U (C_D Re) balances the weight less buoyancy (rho_p - rho_g) (pi d^3/6) g. Found by
// bisection: C_D >= 0.43 everywhere (Schiller-Naumann falls to 0.439 at Re = 1000), so the drag at
// C_D = 0.4's terminal velocity already exceeds the weight.
double terminal_velocity(double delta_rho, double rho_g, double mu, double diameter, double g,
                         double newton) {
  if (!(delta_rho > 0 && rho_g > 0 && mu > 0 && diameter > 0 && g > 0)) return 0;
  const double weight = delta_rho * kPi * diameter * diameter * diameter / 6 * g;
  const auto drag = [&](double u) {
    const double re = rho_g * u * diameter / mu;
    return kPi / 8 * mu * diameter * u * drag_coefficient_times_re(re, newton);
  };
  double low = 0;
  double high = std::sqrt(4 * delta_rho * g * diameter / (3 * 0.4 * rho_g));
  for (int i = 0; i < 200 && high - low > 1e-15 * high; ++i) {
    const double middle = 0.5 * (low + high);
    (drag(middle) < weight ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

// C_D of a sphere above Re = 1000 for the drag law (docs/model.md section 3).
double newton_drag_coefficient(DragModel drag) { return drag == DragModel::seed ? 0.43 : 0.44; }

// Derived::inlet_velocity_max and gas_cfl_velocity (U_max, and with the jets over an orifice,
// where overlapping jets add up); 0 without the coupled gas.
void fill_inlet_velocities(const Case& setup, Derived& d) {
  const bool coupled = setup.gas.model == GasModel::coupled;
  d.gas_cfl_velocity = coupled ? setup.inlet.velocity : 0;
  for (const InletPoint& point : setup.inlet.schedule)
    d.gas_cfl_velocity = std::max(d.gas_cfl_velocity, point.u);
  d.inlet_velocity_max = d.gas_cfl_velocity;
  d.gas_cfl_velocity += coupled ? peak_jet_velocity(setup.inlet.jets) : 0;
}

// Derived::lid_overlap and lid_velocity_limit at inlet velocity u (no jets: they are local). The
// top layer's particles each sit on a spring k_n, or on Hertz's (d.hertz_e_star_pw > 0), whose
// contacts the load also stiffens (press_hertz_bed).
void fill_lid_load(Derived& d, const BedMaterial& material, double k_n, double u) {
  if (!(d.expected_bed_height > 0)) return;
  constexpr double kEpsSettled = 1 - kSettledSolidFraction;
  const double diameter = material.particle_diameter;
  const double per_area = 6 * kSettledSolidFraction / (kPi * diameter * diameter);  // top layer
  const double spring_load = k_n * diameter * per_area;  // N/m^2 per d of overlap
  const double e_star = d.hertz_e_star_pw, radius = diameter / 2;
  try {
    const double load =
        ergun_gradient(material, kEpsSettled, u) * d.expected_bed_height - d.bed_weight_per_area;
    const double force = std::max(0.0, load) / per_area;  // on one top-layer particle, N
    d.lid_overlap = e_star > 0 ? hertz_static_overlap(e_star, radius, force) / diameter
                               : std::max(0.0, load) / spring_load;
    const double limit_load =
        e_star > 0 ? hertz_force(e_star, radius, kLidOverlapLimit * diameter) * per_area
                   : kLidOverlapLimit * spring_load;
    d.lid_velocity_limit = ergun_velocity(
        material, kEpsSettled, (limit_load + d.bed_weight_per_area) / d.expected_bed_height);
    press_hertz_bed(d, diameter, force);
  } catch (const std::invalid_argument&) {  // a value validation refuses on its own
  }
}

}  // namespace

bool plug_can_strike_lid(const Derived& d) {
  return d.impact_velocity > 0 && d.inlet_velocity_max > d.impact_velocity;
}

double stable_inlet_velocity(const Case& setup) {
  if (setup.contact.model != ContactModel::hertz || setup.gas.model != GasModel::coupled) return 0;
  Case trial = setup;
  trial.inlet.schedule.clear();
  trial.inlet.jets.clear();
  const auto stable = [&trial](double u) {
    trial.inlet.velocity = u;
    derive(trial);
    return trial.derived.dt <= trial.derived.stability_limit;
  };
  double lo = 0, hi = kMaxInletVelocity;
  if (stable(hi) || !stable(lo)) return 0;
  for (int n = 0; n < 20; ++n) (stable(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);  // 3e-5 m/s
  return lo;
}

// --- Names of the output choices ---

std::string_view name_of(ColourMode mode) { return name_of(kColourNames, mode); }
std::string_view name_of(ViewMode mode) { return name_of(kViewNames, mode); }
std::string_view name_of(RenderBackend backend) { return name_of(kBackendNames, backend); }
std::string_view name_of(VtkCompression compression) {
  return name_of(kCompressionNames, compression);
}
std::string_view name_of(ParticleFormat format) { return name_of(kParticleFormatNames, format); }

// --- inlet_velocity ---

double tangential_stiffness(const ContactConfig& contact) {
  if (contact.tangential_ratio > 0) return contact.tangential_ratio * contact.stiffness;
  return 2.0 * (1.0 - contact.poisson) / (2.0 - contact.poisson) * contact.stiffness;
}

double inlet_velocity(const InletConfig& inlet, double t) {
  return inlet.schedule.empty() ? inlet.velocity : scheduled_velocity(inlet.schedule, t);
}

double scheduled_velocity(const std::vector<InletPoint>& points, double t) {
  // The first point later than t; at a step (equal times) that skips to the later point.
  const auto next = std::upper_bound(points.begin(), points.end(), t,
                                     [](double time, const InletPoint& p) { return time < p.t; });
  if (next == points.begin()) return points.front().u;
  if (next == points.end()) return points.back().u;
  const InletPoint& before = *(next - 1);
  return before.u + (next->u - before.u) * (t - before.t) / (next->t - before.t);
}

double peak_jet_velocity(const std::vector<InletJet>& jets) {
  double peak = 0;
  for (const InletJet& a : jets) {
    double here = 0;  // the jets open over a's middle (its own included)
    for (const InletJet& b : jets)
      if (std::fabs(a.center - b.center) < 0.5 * (a.width + b.width)) here += b.velocity;
    peak = std::max(peak, here);
  }
  return peak;
}

// --- CaseError ---

CaseError::CaseError(std::vector<std::string> problems)
    : std::runtime_error(join(problems)), problems_(std::move(problems)) {}

Case load_case(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  constexpr std::uintmax_t kLargestCaseFile = 16 << 20;  // a case file is a few kB
  std::error_code ignored;
  std::ifstream file(path, std::ios::binary);
  if (!file || std::filesystem::is_directory(path, ignored)) {
    throw CaseError({path.string() + ": cannot open case file"});
  }
  if (!std::filesystem::is_regular_file(path, ignored))
    throw CaseError({path.string() + ": not a regular file; give the path of a .toml case file"});
  if (std::filesystem::file_size(path, ignored) > kLargestCaseFile)
    throw CaseError({path.string() + ": larger than 16 MB; a case file is a few kB of TOML"});
  std::ostringstream text;
  text << file.rdbuf();
  return load_text(text.str(), path.string(), overrides);
}

Case load_case_string(const std::string& toml_text, const std::vector<std::string>& overrides) {
  return load_text(toml_text, "<string>", overrides);
}

// --- derive ---

// Model.md section 2. Also resolves wall_restitution/wall_friction < 0 to the particle-particle
// values (and front_back_friction < 0 to the wall's), so the code reading the Case never sees the
// "same as" marker.
void derive(Case& setup) {
  ContactConfig& contact = setup.contact;
  if (contact.wall_restitution < 0) contact.wall_restitution = contact.restitution;
  if (contact.wall_friction < 0) contact.wall_friction = contact.friction;
  if (contact.front_back_friction < 0) contact.front_back_friction = contact.wall_friction;

  Derived& d = setup.derived;
  // The largest inlet velocities first: Hertz's stability limits take the stiffest impact a plug
  // the gas lifts can make, at up to U (docs/model.md section 2.7).
  fill_inlet_velocities(setup, d);
  derive_contact(setup, d);
  const double diameter = setup.particles.diameter;

  const double base_area = setup.column.width * setup.column.depth;
  const double solid_volume = setup.particles.count * d.particle_volume;
  const double theta = sim::radians(setup.column.angle_deg);
  d.expected_bed_height = solid_volume / (kSettledSolidFraction * base_area);
  d.bed_weight_per_area = solid_volume * (setup.particles.density - setup.gas.density) * kGravity *
                          std::cos(theta) / base_area;

  // Gas (docs/model.md sections 3 and 6). A gas.cell_size > 0 chooses the grid.
  GasConfig& gas = setup.gas;
  if (gas.cell_size > 0 && std::isfinite(gas.cell_size)) {
    constexpr double kMostCells = 1e9;  // validation allows 2000; this only keeps an int an int
    gas.cells_y =
        static_cast<int>(std::min(cell_count(setup.column.width, gas.cell_size), kMostCells));
    gas.cells_z =
        static_cast<int>(std::min(cell_count(setup.column.height, gas.cell_size), kMostCells));
  }
  d.gas_cell_x = gas.cells_x > 0 ? setup.column.depth / gas.cells_x : 0;
  d.gas_cell_y = gas.cells_y > 0 ? setup.column.width / gas.cells_y : 0;
  d.gas_cell_z = gas.cells_z > 0 ? setup.column.height / gas.cells_z : 0;
  const double jets = gas.model == GasModel::coupled ? peak_jet_velocity(setup.inlet.jets) : 0;
  const double smallest_cell = gas.cells_x > 1
                                   ? std::min({d.gas_cell_x, d.gas_cell_y, d.gas_cell_z})
                                   : std::min(d.gas_cell_y, d.gas_cell_z);
  d.gas_cell_min = smallest_cell;
  d.gas_cfl = smallest_cell > 0 && gas.eps_floor > 0
                  ? d.gas_cfl_velocity / gas.eps_floor * d.dt * d.gas_every / smallest_cell
                  : 0;
  d.gas_velocity_limit =
      d.dt > 0 && d.gas_every > 0
          ? std::max(0.0, gas.eps_floor * smallest_cell / (d.dt * d.gas_every) - jets)
          : 0;
  const double delta_rho = setup.particles.density - gas.density;
  const BedMaterial material{diameter, setup.particles.density, gas.density, gas.viscosity};
  d.lid_overlap = d.lid_velocity_limit = 0;
  if (gas.model == GasModel::coupled) fill_lid_load(d, material, d.k_n, d.inlet_velocity_max);
  d.umf_ergun = umf_or_zero([&] { return ergun_umf(material, kEpsMf, kGravity); });
  d.umf_ergun_tilted =
      umf_or_zero([&] { return ergun_umf(material, kEpsMf, kGravity * std::cos(theta)); });
  d.umf_wen_yu = umf_or_zero([&] { return wen_yu_umf(material, kGravity); });
  d.terminal_velocity = terminal_velocity(delta_rho, gas.density, gas.viscosity, diameter, kGravity,
                                          newton_drag_coefficient(gas.drag));
}

// --- describe_derived ---

std::string describe_derived(const Case& setup) {
  Case resolved = setup;
  derive(resolved);
  const Derived& d = resolved.derived;
  std::ostringstream out;
  const auto row = [&out](std::string_view label, std::string_view symbol, const std::string& value,
                          std::string_view unit, std::string_view note = {}) {
    out << "  " << std::left << std::setw(26) << label << std::setw(10) << symbol << std::right
        << std::setw(11) << value << "  " << std::left;
    if (note.empty()) {
      out << unit << '\n';
    } else {
      out << std::setw(8) << unit << "  " << note << '\n';
    }
  };
  const auto v = [](double value) { return format_sig(value, 4); };

  out << "Derived numbers (docs/model.md section 2)\n";
  row("particle volume", "V_p", v(d.particle_volume), "m^3", "pi d^3 / 6");
  row("particle mass", "m", v(d.particle_mass), "kg");
  row("moment of inertia", "I", v(d.moment_of_inertia), "kg m^2", "2/5 m r^2");
  row("reduced mass p-p", "m*", v(d.reduced_mass_pp), "kg", "m / 2");
  const bool hertz = resolved.contact.model == ContactModel::hertz;
  if (hertz) {
    row("contact law", "", "hertz", "", "Hertz-Mindlin, docs/model.md section 2.7");
    row("effective modulus p-p", "E*_pp", v(d.hertz_e_star_pp), "Pa", "E / (2 (1 - nu^2))");
    row("effective modulus p-w", "E*_pw", v(d.hertz_e_star_pw), "Pa");
    row("reference impact", "v_ref", v(resolved.contact.reference_speed), "m/s",
        "contact.reference_speed: t_c (a preset's dt)");
    row("stiffest impact", "v_stab", v(d.stability_speed), "m/s",
        "max(v_ref, U_max): the peak overlap and stiffness below, the limits");
    row("peak overlap p-p", "delta_max", v(d.peak_overlap_pp), "m",
        "= " + format_sig(d.peak_overlap_pp / resolved.particles.diameter, 3) + " d_p");
    row("peak normal stiffness", "S_n", v(d.k_n), "N/m", "2 E* sqrt(R* delta_max)");
    if (d.pressed_stiffness > 0)
      row("  pressed on the lid", "S_n_lid", v(d.pressed_stiffness), "N/m",
          "p-p under the lid load at U_max; the packed limit takes the larger");
  }
  row("tangential stiffness", "k_t", v(d.k_t), "N/m",
      setup.contact.tangential_ratio > 0
          ? "contact.tangential_ratio " + format_sig(setup.contact.tangential_ratio, 4) +
                (hertz ? " S_n" : " k_n")
          : std::string(hertz ? "8 G* sqrt(R* delta_max)" : "2(1-nu)/(2-nu) k_n"));
  row("damping ratio p-p", "zeta_pp", v(d.zeta_pp), "-");
  row("damping ratio p-w", "zeta_pw", v(d.zeta_pw), "-");
  row("normal dashpot p-p", "eta_n_pp", v(d.eta_n_pp), "N s/m");
  row("normal dashpot p-w", "eta_n_pw", v(d.eta_n_pw), "N s/m");
  row("contact time p-p", "t_c_pp", v(d.contact_time_pp), "s");
  row("contact time p-w", "t_c_pw", v(d.contact_time_pw), "s");
  row("Tsuji step T/10", "T/10", v(d.tsuji_dt), "s",
      hertz ? "2 pi sqrt(m/S_n) / 10" : "2 pi sqrt(m/k_n) / 10");
  row("time step in use", "dt", v(d.dt), "s",
      "fidelity \"" + std::string(name_of(kFidelityNames, resolved.time.fidelity)) + "\"");
  row("dt / t_c_pp", "", v(d.contact_time_pp > 0 ? d.dt / d.contact_time_pp : 0), "-",
      v(d.steps_per_contact) + " steps per p-p contact");
  row("stability limit", "dt_max", v(d.stability_limit), "s",
      "packed bed (6 contacts); margin dt_max / dt = " +
          v(d.dt > 0 ? d.stability_limit / d.dt : 0));
  row("  one pair", "", v(d.stability_limit_pair), "s", "docs/model.md section 2");
  row("rotational mode", "w_rot dt", v(d.rotational_omega_dt), "-",
      "6 tangential springs; lost above 2 (dt > " + v(d.rotational_limit) + " s)");
  if (hertz)
    row("Rayleigh time", "T_R", v(d.rayleigh_time), "s",
        "dt / T_R = " + v(d.rayleigh_time > 0 ? d.dt / d.rayleigh_time : 0) +
            " (the Rayleigh criterion: 0.1-0.3)");
  row("expected bed height", "h_bed", v(d.expected_bed_height), "m", "at solid fraction 0.60");
  row("bed weight per area", "dP", v(d.bed_weight_per_area / 1000), "kPa",
      "fluidized plateau at " + format_sig(resolved.column.angle_deg, 3) + " deg");

  const GasConfig& gas = resolved.gas;
  const double diameter = resolved.particles.diameter;
  out << "\nGas (docs/model.md section 3)\n";
  if (gas.model == GasModel::none) {
    out << "  gas.model = \"none\": DEM only, no gas is solved; the numbers below are for "
           "reference\n";
  }
  row("gas model", "", std::string(name_of(kGasModelNames, gas.model)), "",
      "drag \"" + std::string(name_of(kDragNames, gas.drag)) + "\", eps floor " + v(gas.eps_floor));
  if (gas.cells_x > 1)
    row("grid", "nx,ny,nz",
        std::to_string(gas.cells_x) + " x " + std::to_string(gas.cells_y) + " x " +
            std::to_string(gas.cells_z),
        "-", "the 3-D gas");
  else
    row("grid", "ny x nz", std::to_string(gas.cells_y) + " x " + std::to_string(gas.cells_z), "-");
  const auto per_particle = [&](double cell) {
    return diameter > 0 ? "= " + format_sig(cell / diameter, 3) + " d_p" : std::string();
  };
  if (gas.cells_x > 1)
    row("cell size through D", "dx", v(d.gas_cell_x * 1000), "mm", per_particle(d.gas_cell_x));
  row("cell size across W", "dy", v(d.gas_cell_y * 1000), "mm", per_particle(d.gas_cell_y));
  row("cell size along H", "dz", v(d.gas_cell_z * 1000), "mm", per_particle(d.gas_cell_z));
  row("u_mf Ergun", "u_mf", v(d.umf_ergun), "m/s", "eps_mf 0.45, g");
  row("u_mf Ergun tilted", "u_mf_t", v(d.umf_ergun_tilted), "m/s",
      "eps_mf 0.45, g cos(" + format_sig(resolved.column.angle_deg, 3) + " deg)");
  row("u_mf Wen-Yu", "u_mf_WY", v(d.umf_wen_yu), "m/s", "C1 = 33.7, C2 = 0.0408");
  const double re_t =
      gas.viscosity > 0 ? gas.density * d.terminal_velocity * diameter / gas.viscosity : 0;
  row("terminal velocity", "u_t", v(d.terminal_velocity), "m/s",
      "single sphere, C_D " + format_sig(newton_drag_coefficient(gas.drag), 2) +
          " above Re 1000; Re = " + format_sig(re_t, 3));
  const InletConfig& inlet = resolved.inlet;
  if (inlet.schedule.empty()) {
    row("inlet velocity", "U", v(inlet.velocity), "m/s",
        d.umf_ergun > 0 && inlet.velocity > 0
            ? "= " + format_sig(inlet.velocity / d.umf_ergun, 3) + " u_mf (Ergun)"
            : std::string());
  } else {
    const auto [low, high] =
        std::minmax_element(inlet.schedule.begin(), inlet.schedule.end(),
                            [](const InletPoint& a, const InletPoint& b) { return a.u < b.u; });
    row("inlet velocity", "U(t)", v(low->u) + ".." + v(high->u), "m/s",
        "schedule of " + std::to_string(inlet.schedule.size()) +
            (inlet.schedule.size() == 1 ? " point" : " points") +
            " to t = " + v(inlet.schedule.back().t) + " s");
  }
  row("gas CFL", "CFL", v(d.gas_cfl), "-",
      "U_max " + v(d.gas_cfl_velocity) + " m/s / eps_floor, at most 1");
  if (gas.model == GasModel::coupled) {
    row("lid-held overlap", "delta_lid", v(d.lid_overlap), "d",
        "a bed held on the lid at U_max; at most " + v(kLidOverlapLimit) +
            " (U <= " + v(d.lid_velocity_limit) + " m/s)");
    row("impact speed at 0.5 d", "v_imp", v(d.impact_velocity), "m/s",
        "a particle striking a wall head-on; a plug rises at up to U (warned above)");
  }
  row("gas time step", "dt_gas", v(d.dt * d.gas_every), "s",
      "every " + std::to_string(d.gas_every) + " DEM step" + (d.gas_every == 1 ? "" : "s") +
          (resolved.time.gas_every > 0 ? "" : " (time.fidelity)"));
  return out.str();
}

}  // namespace sim
