// The case keys, each declared once: name, type, unit, allowed values, doc line, and the field of
// sim::Case that holds it (its default sits on that field). Reading with the range check, the
// resolved TOML (to_toml), `fluidbed check --keys` and the README's case-file table all follow this
// table. Rules between keys and on the derived numbers are in sim/case/validate.cpp.
//
// To add a key: a field with its default in sim/case.h, one row below, and its use.
#include "sim/parameters.h"

#include "sim/case/format.h"
#include "sim/case/jets.h"
#include "sim/case/names.h"
#include "sim/case/parameter_table.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace sim {

std::string Range::text() const {
  using casefile::format_sig;
  const bool low = std::isfinite(lo), high = std::isfinite(hi);
  if (low && !high) return (lo_open ? "> " : ">= ") + format_sig(lo, 6);
  if (!low && high) return (hi_open ? "< " : "<= ") + format_sig(hi, 6);
  if (!low && !high) return "any number";
  return std::string("in ") + (lo_open ? "(" : "[") + format_sig(lo, 6) + ", " + format_sig(hi, 6) +
         (hi_open ? ")" : "]");
}

namespace casefile {
namespace {

constexpr std::int64_t kMinPixels = 16, kMaxPixels = 7680;
constexpr std::int64_t kMaxThreads = 1024;
constexpr std::int64_t kIntMax = std::numeric_limits<int>::max();
constexpr std::int64_t kInt64Max = std::numeric_limits<std::int64_t>::max();

constexpr Range positive{0, kUnbounded, true};
constexpr Range non_negative{0, kUnbounded};
constexpr Range any_number{};

// " m", " m/s"; nothing for a dimensionless "-".
std::string unit_suffix(std::string_view unit) {
  return unit == "-" || unit.empty() ? std::string() : " " + std::string(unit);
}

// --- Builders: one per kind of key ---

// A number in `range`; `also` accepts values outside it that mean something (described by
// `note`, which follows the range in the message: ", or 0 for none").
template <class Field>
Parameter number(std::string path, Field field, std::string unit, Range range, std::string doc,
                 std::string note = {}, bool (*also)(double) = nullptr) {
  const std::string allowed = range.text() + unit_suffix(unit) + note;
  Parameter p{path, "number", unit, allowed, std::move(doc), {}, {}, {}};
  p.read = [path, field, range, also, allowed](CaseReader& in, Case& setup) {
    const std::optional<double> value = in.number(path);
    if (!value) return;
    if (!range.contains(*value) && !(also != nullptr && also(*value))) {
      in.problem(path, "must be " + allowed, in.written(path));
      return;
    }
    field(setup) = *value;
  };
  p.write = [field](const Case& setup) { return format_double(field(setup)); };
  return p;
}

template <class Field>
Parameter integer(std::string path, Field field, std::string unit, std::int64_t lo, std::int64_t hi,
                  std::string doc, std::string note = {}) {
  const std::string range = hi == kInt64Max
                                ? ">= " + std::to_string(lo)
                                : "in " + std::to_string(lo) + ".." + std::to_string(hi);
  const std::string allowed = range + unit_suffix(unit) + note;
  Parameter p{path, "integer", unit, allowed, std::move(doc), {}, {}, {}};
  p.read = [path, field, lo, hi, allowed](CaseReader& in, Case& setup) {
    const std::optional<std::int64_t> value = in.integer(path);
    if (!value) return;
    if (*value < lo || *value > hi) {
      in.problem(path, "must be " + allowed, in.written(path));
      return;
    }
    using T = std::remove_reference_t<decltype(field(setup))>;
    field(setup) = static_cast<T>(*value);
  };
  p.write = [field](const Case& setup) { return std::to_string(field(setup)); };
  return p;
}

template <class Field>
Parameter boolean(std::string path, Field field, std::string doc) {
  Parameter p{path, "boolean", "-", "true | false", std::move(doc), {}, {}, {}};
  p.read = [path, field](CaseReader& in, Case& setup) {
    if (const std::optional<bool> value = in.boolean(path)) field(setup) = *value;
  };
  p.write = [field](const Case& setup) { return std::string(field(setup) ? "true" : "false"); };
  return p;
}

template <class E, std::size_t N, class Field>
Parameter choice(std::string path, Field field, const Names<E, N>& names, std::string doc) {
  std::string allowed;
  for (const auto& entry : names) allowed += (allowed.empty() ? "" : " | ") + quote(entry.first);
  Parameter p{path, "string", "-", allowed, std::move(doc), {}, {}, {}};
  p.read = [path, field, &names](CaseReader& in, Case& setup) {
    if (const std::optional<std::size_t> index = in.choice(path, names_of(names)))
      field(setup) = names[*index].second;
  };
  p.write = [field, &names](const Case& setup) { return quote(name_of(names, field(setup))); };
  return p;
}

template <class Field>
Parameter text(std::string path, Field field, std::string allowed, std::string doc) {
  Parameter p{path, "string", "-", std::move(allowed), std::move(doc), {}, {}, {}};
  p.read = [path, field](CaseReader& in, Case& setup) {
    const toml::node* node = in.find(path);
    if (node == nullptr) return;
    if (const auto* value = node->as_string()) {
      field(setup) = value->get();
    } else {
      in.problem(path, "must be a string in quotes", format_node(*node));
    }
  };
  p.write = [field](const Case& setup) { return quote(field(setup)); };
  return p;
}

// --- Keys with a shape of their own ---

// [a, b]: two integers, each in lo..hi (gas.cells, output.resolution).
template <class FieldA, class FieldB>
Parameter integer_pair(std::string path, FieldA a, FieldB b, std::string shape, std::string unit,
                       std::int64_t lo, std::int64_t hi, std::string doc, std::string example,
                       std::string what) {
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
  Parameter p{path, shape, unit, "each in " + range, std::move(doc), {}, {}, {}};
  p.read = [=](CaseReader& in, Case& setup) {
    const toml::node* node = in.find(path);
    if (node == nullptr) return;
    const auto* array = node->as_array();
    if (array == nullptr || array->size() != 2 || !(*array)[0].is_integer() ||
        !(*array)[1].is_integer()) {
      in.problem(path, "must be an array of two integers " + shape + " " + what + example,
                 format_node(*node));
      return;
    }
    const std::int64_t first = (*array)[0].as_integer()->get();
    const std::int64_t second = (*array)[1].as_integer()->get();
    if (first < lo || first > hi || second < lo || second > hi) {
      in.problem(path, "each must be in " + range + unit_suffix(unit), format_node(*node));
      return;
    }
    a(setup) = static_cast<int>(first);
    b(setup) = static_cast<int>(second);
  };
  p.write = [a, b](const Case& setup) {
    std::string text(1, '[');
    text += std::to_string(a(setup));
    text += ", ";
    text += std::to_string(b(setup));
    return text + "]";
  };
  return p;
}

// gas.cells: [ny, nz] (the depth-averaged gas) or [nx, ny, nz] (the 3-D gas), each in 1..hi.
Parameter gas_cells_key(std::int64_t hi) {
  const std::string range = "1.." + std::to_string(hi);
  Parameter p{"gas.cells",
              "[ny, nz] or [nx, ny, nz]",
              "-",
              "each in " + range,
              "gas cells across W and along H, each at least one particle diameter; with three, "
              "nx through the depth D first (the 3-D gas)",
              {},
              {},
              {}};
  p.read = [=](CaseReader& in, Case& setup) {
    const std::string path = "gas.cells";
    const toml::node* node = in.find(path);
    if (node == nullptr) return;
    const auto* array = node->as_array();
    const bool shaped = array != nullptr && (array->size() == 2 || array->size() == 3) &&
                        std::all_of(array->begin(), array->end(),
                                    [](const toml::node& n) { return n.is_integer(); });
    if (!shaped) {
      in.problem(path,
                 "must be an array of two integers [ny, nz] (cells across W, along H) or three "
                 "[nx, ny, nz] (through the depth D first: the 3-D gas)",
                 format_node(*node));
      return;
    }
    std::int64_t n[3] = {1, 0, 0};
    const std::size_t skip = array->size() == 2 ? 1 : 0;
    for (std::size_t i = 0; i < array->size(); ++i) n[i + skip] = (*array)[i].as_integer()->get();
    if (std::any_of(n, n + 3, [&](std::int64_t v) { return v < 1 || v > hi; })) {
      in.problem(path, "each must be in " + range, format_node(*node));
      return;
    }
    setup.gas.cells_x = static_cast<int>(n[0]);
    setup.gas.cells_y = static_cast<int>(n[1]);
    setup.gas.cells_z = static_cast<int>(n[2]);
  };
  p.write = [](const Case& setup) {
    const GasConfig& g = setup.gas;
    std::string text(1, '[');
    if (g.cells_x != 1) text += std::to_string(g.cells_x) + ", ";
    return text + std::to_string(g.cells_y) + ", " + std::to_string(g.cells_z) + "]";
  };
  return p;
}

std::string list_text(const std::vector<double>& values) {
  std::string written = "[";
  for (std::size_t i = 0; i < values.size(); ++i)
    written += (i ? ", " : "") + format_double(values[i]);
  return written + "]";
}

// A list of at least `min_size` numbers, each in `range`; a problem names the entry (0-based).
template <class Field>
Parameter number_list(std::string path, Field field, std::string unit, std::size_t min_size,
                      Range range, std::string doc) {
  const std::string each = range.text() + unit_suffix(unit);
  Parameter p{path,
              "[numbers]",
              unit,
              ">= " + std::to_string(min_size) + " numbers, each " + each,
              std::move(doc),
              {},
              {},
              {}};
  p.read = [=](CaseReader& in, Case& setup) {
    const toml::node* node = in.find(path);
    if (node == nullptr) return;
    const auto* array = node->as_array();
    if (array == nullptr || array->size() < min_size) {
      in.problem(path,
                 "must be an array of at least " + std::to_string(min_size) + " number" +
                     (min_size == 1 ? "" : "s") + ", each " + each,
                 format_node(*node));
      return;
    }
    std::vector<double> values;
    for (std::size_t i = 0; i < array->size(); ++i) {
      const std::optional<double> v = number_of((*array)[i]);
      if (!v || !range.contains(*v)) {
        in.problems.push_back(path + "[" + std::to_string(i) + "]: must be a number " + each +
                              " (got " + format_node((*array)[i]) + ")");
        continue;
      }
      values.push_back(*v);
    }
    if (values.size() == array->size()) {
      field(setup) = std::move(values);
    } else {
      in.mark_bad(path);
    }
  };
  p.write = [field](const Case& setup) { return list_text(field(setup)); };
  return p;
}

// inlet.schedule = [[t, U], ...]: t >= 0 and non-decreasing, U in kInletVelocityRange.
void read_schedule(CaseReader& in, Case& setup) {
  const std::string path = "inlet.schedule";
  const toml::node* node = in.find(path);
  if (node == nullptr) return;
  const auto* array = node->as_array();
  if (array == nullptr) {
    in.problem(path, "must be an array of [t, U] points (s, m/s), e.g. [[0.0, 4.5], [2.0, 3.0]]",
               format_node(*node));
    return;
  }
  const std::string u_range = kInletVelocityRange.text() + " m/s";
  std::vector<InletPoint> points;
  bool ok = true;
  const auto refuse = [&](const std::string& entry, const std::string& message,
                          const std::string& got) {
    in.problems.push_back(entry + ": " + message + " (got " + got + ")");
    ok = false;
  };
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& entry = (*array)[i];
    const std::string entry_path = path + "[" + std::to_string(i) + "]";
    const auto* pair = entry.as_array();
    const std::optional<double> t =
        pair != nullptr && pair->size() == 2 ? number_of((*pair)[0]) : std::nullopt;
    const std::optional<double> u =
        pair != nullptr && pair->size() == 2 ? number_of((*pair)[1]) : std::nullopt;
    if (!t || !u) {
      refuse(entry_path, "must be [t, U], two finite numbers (s, m/s)", format_node(entry));
      continue;
    }
    const std::string t_text = format_node((*pair)[0]), u_text = format_node((*pair)[1]);
    if (*t < 0) {
      refuse(entry_path, "t must be >= 0 s", "t = " + t_text);
    } else if (!points.empty() && *t < points.back().t) {
      refuse(entry_path, "times must not decrease",
             "t = " + t_text + " after " + format_double(points.back().t));
    }
    if (!kInletVelocityRange.contains(*u))
      refuse(entry_path, "U must be " + u_range, "U = " + u_text);
    points.push_back({*t, *u});
  }
  if (ok) {
    setup.inlet.schedule = std::move(points);
  } else {
    in.mark_bad(path);
  }
}

std::string write_schedule(const Case& setup) {
  std::string points = "[";
  for (const InletPoint& point : setup.inlet.schedule) {
    points += points.size() > 1 ? ", " : "";
    points += '[';
    points += format_double(point.t);
    points += ", ";
    points += format_double(point.u);
    points += ']';
  }
  return points + "]";
}

bool negative(double v) { return v < 0; }
bool zero(double v) { return v == 0; }

// The accessor of a field of sim::Case, for a const or a mutable case.
#define FIELD(member) \
  [](auto& c) -> auto& { return c.member; }

constexpr Range angle = kAngleRange, inlet = kInletVelocityRange;
constexpr Range positive_velocity{0, kInletVelocityRange.hi, true};
// A column up to 100 m on a side (a lab bed is under 10 m; beyond, the cell counts overflow).
constexpr Range column_length{0, 100, true};
constexpr Range fraction_open{0, 1, true, true};

// The column, the particles and their contact law.
std::vector<Parameter> bed_keys() {
  return {
      // [column]
      number("column.width", FIELD(column.width), "m", column_length,
             "W, along Y (Y = 0 is the upper wall when tilted)"),
      number("column.depth", FIELD(column.depth), "m", column_length,
             "D, along X (the thin direction)"),
      number("column.height", FIELD(column.height), "m", column_length,
             "H, along Z (Z = 0 is the gas distributor)"),
      number("column.angle_deg", FIELD(column.angle_deg), "degrees", angle,
             "inclination from vertical; gravity = g0 (0, sin, -cos)"),
      // [particles]
      integer("particles.count", FIELD(particles.count), "-", 1, kMaxParticles, "N, spheres"),
      number("particles.diameter", FIELD(particles.diameter), "m", positive, "d_p"),
      number("particles.density", FIELD(particles.density), "kg/m^3", positive, "rho_p"),
      integer("particles.seed", FIELD(particles.seed), "-", 0, kInt64Max,
              "pouring seed (same seed, same bed, bit for bit)"),
      choice("particles.tracer", FIELD(particles.tracer), kTracerNames,
             "tracer groups after settling: lower/upper half along gravity, upper-/lower-wall "
             "half, or all 0"),
      text("particles.from", FIELD(particles.from), "a path, or \"\" to pour",
           "start from this bed instead of a pour: a checkpoint (.fbck) or a particle CSV "
           "(particles_*.csv columns); relative to the case's folder; keeps the file's groups"),
      // [contact]
      choice("contact.model", FIELD(contact.model), kContactModelNames,
             "linear spring-dashpot on contact.stiffness, or Hertz-Mindlin on "
             "contact.youngs_modulus and contact.poisson (docs/model.md section 2.7)"),
      number("contact.stiffness", FIELD(contact.stiffness), "N/m", positive,
             "k_n, linear normal spring (contact.model = \"linear\")"),
      number("contact.youngs_modulus", FIELD(contact.youngs_modulus), "Pa", positive,
             "E of the particles (contact.model = \"hertz\", which needs it)",
             ", or 0 for not given", zero),
      number("contact.wall_youngs_modulus", FIELD(contact.wall_youngs_modulus), "Pa", positive,
             "E of the walls (hertz)", ", or < 0 for the same as contact.youngs_modulus", negative),
      number("contact.wall_poisson", FIELD(contact.wall_poisson), "-", Range{0, 0.5, false, true},
             "nu of the walls (hertz)", ", or < 0 for the same as contact.poisson", negative),
      number("contact.reference_speed", FIELD(contact.reference_speed), "m/s", positive,
             "impact speed at which a Hertz contact's t_c (a preset's dt = t_c/N) and the packed "
             "bed's peak stiffness are taken (one pair's limit: at the larger of it and U)"),
      number("contact.restitution", FIELD(contact.restitution), "-", Range{0, 1, true},
             "e, particle-particle", "; 0 is not allowed, the dashpot uses ln e"),
      number("contact.friction", FIELD(contact.friction), "-", non_negative,
             "mu_f, particle-particle (Coulomb)"),
      number("contact.poisson", FIELD(contact.poisson), "-", Range{0, 0.5, false, true},
             "nu: k_t = 2(1-nu)/(2-nu) k_n (Mindlin); with hertz also E* and G*"),
      number("contact.tangential_ratio", FIELD(contact.tangential_ratio), "-", Range{0, 2},
             "k_t / k_n in place of Mindlin's (2/7: periods matched)",
             "; 0 = Mindlin from contact.poisson"),
      number("contact.wall_restitution", FIELD(contact.wall_restitution), "-", Range{0, 1, true},
             "e, particle-wall", ", or < 0 for the same as contact.restitution", negative),
      number("contact.wall_friction", FIELD(contact.wall_friction), "-", non_negative,
             "mu_f, particle-wall", ", or < 0 for the same as contact.friction", negative),
      number("contact.front_back_friction", FIELD(contact.front_back_friction), "-", non_negative,
             "mu_f on the front and back walls (X = 0, X = D: the thin direction)",
             ", or < 0 for the same as contact.wall_friction", negative),
      number("contact.rolling_friction", FIELD(contact.rolling_friction), "-", non_negative,
             "mu_r: a torque mu_r R* F_n against the relative rolling of every contact "
             "(Ai et al. 2011, model A)",
             "; 0 = none"),
      choice("contact.tangential_damping", FIELD(contact.tangential_damping), kDampingNames,
             "eta_t from k_t (mindlin), or eta_t = eta_n (normal)"),
      boolean("contact.clamp_normal", FIELD(contact.clamp_normal),
              "forbid attractive normal force at the end of a contact"),
  };
}

// The gas, its inlet and the time step.
std::vector<Parameter> gas_keys() {
  return {
      // [gas]
      choice("gas.model", FIELD(gas.model), kGasModelNames,
             "none: DEM only; coupled: the locally averaged gas"),
      number("gas.density", FIELD(gas.density), "kg/m^3", positive, "rho_g (air: 1.205)"),
      number("gas.viscosity", FIELD(gas.viscosity), "Pa s", positive, "mu (air: 1.8e-5)"),
      gas_cells_key(kMaxGasCells),
      number("gas.cell_size", FIELD(gas.cell_size), "m", non_negative,
             "> 0: cells of about this size instead of gas.cells (written back as gas.cells)",
             "; 0 uses gas.cells"),
      choice("gas.drag", FIELD(gas.drag), kDragNames,
             "seed: Ergun / Wen-Yu eps^-2.7, C_D 0.43; gidaspow: eps^-2.65, 0.44; "
             "gidaspow-smooth: blended across eps 0.8"),
      number("gas.eps_floor", FIELD(gas.eps_floor), "-", Range{0.05, 0.9, false, true},
             "lowest void fraction the gas solver sees"),
      // [inlet]
      number("inlet.velocity", FIELD(inlet.velocity), "m/s", inlet,
             "U, constant superficial gas velocity"),
      Parameter{"inlet.schedule",
                "[[t, U], ...]",
                "s, m/s",
                "t >= 0 non-decreasing, U " + inlet.text() + " m/s",
                "U(t), piecewise linear from gas-on; two points at one t make a step; [] = "
                "constant inlet.velocity",
                {},
                read_schedule,
                write_schedule},
      Parameter{"inlet.jets",
                "[{center, width, velocity, start, duration, x_center, x_width}, ...]",
                "m, m, m/s, s, s, m, m",
                "inside the distributor, width >= one gas cell, velocity " + inlet.text() +
                    " m/s, start and duration >= 0; x_width > 0 only with the 3-D gas",
                "orifices: U + velocity over [center - width/2, center + width/2], open from "
                "start (s after gas-on) for duration (0: stays open), through the whole depth "
                "or (the 3-D gas) over [x_center - x_width/2, x_center + x_width/2]; [] = a "
                "uniform inlet",
                {},
                read_jets,
                write_jets},
      // [time]
      choice("time.fidelity", FIELD(time.fidelity), kFidelityNames,
             "paper (alias seed): dt = 2e-4 s; demo: t_c/4, gas every 2nd step; movie: t_c/5 (at "
             "most 1/omega_rot), every 2nd; resolved: t_c/20; custom: time.dt"),
      number("time.dt", FIELD(time.dt), "s", non_negative,
             "the DEM step; > 0 selects fidelity custom; refused above the packed-bed stability "
             "limit",
             "; 0 lets time.fidelity choose"),
      number("time.end", FIELD(time.end), "s", positive, "simulated time after settling"),
      integer("time.gas_every", FIELD(time.gas_every), "-", 0, 1000, "DEM steps per gas step",
              "; 1 = a gas step every DEM step, 0 = chosen by time.fidelity"),
  };
}

// Filling, numerics and output.
std::vector<Parameter> run_keys() {
  return {
      // [fill]
      number("fill.packing_fraction", FIELD(fill.packing_fraction), "-", Range{0.05, 0.35},
             "solid fraction of the randomly poured cloud"),
      number("fill.max_time", FIELD(fill.max_time), "s", positive, "give up settling after this"),
      number("fill.rest_velocity", FIELD(fill.rest_velocity), "m/s", positive,
             "settled when the rms particle speed is below this"),
      number("fill.max_velocity", FIELD(fill.max_velocity), "m/s", positive,
             "... and no particle is faster than this (rattlers)"),
      boolean("fill.settle", FIELD(fill.settle),
              "settle the poured or read bed before the run (false: start as poured or read)"),
      number("fill.friction", FIELD(fill.friction), "-", non_negative,
             "mu_f of every contact, particle and wall, while pouring and settling (a looser "
             "or denser packing)",
             ", or < 0 for the run's own", negative),
      // [numerics]
      number("numerics.skin", FIELD(numerics.skin), "-", Range{0.05, 1.0},
             "neighbour-list skin, in particle diameters"),
      integer("numerics.threads", FIELD(numerics.threads), "-", 0, kMaxThreads, "OpenMP threads",
              "; 0 means all available cores"),
      // [output]
      number("output.every", FIELD(output.every), "s", positive,
             "simulated time between diagnostics rows"),
      number("output.checkpoint_every", FIELD(output.checkpoint_every), "s", non_negative,
             "between checkpoints (checkpoint/state_NNNNNN.fbck, the last two kept) for "
             "`fluidbed run --resume`",
             "; 0 = only the last state, at the end or when interrupted"),
      number("output.frame_every", FIELD(output.frame_every), "s", non_negative,
             "between rendered frames (PNG), at least dt", "; 0 = no frames"),
      number("output.vtk_every", FIELD(output.vtk_every), "s", non_negative,
             "between ParaView files (.vtu or .vtp, .vti, .pvd), at least dt",
             "; 0 = no ParaView files"),
      integer_pair("output.resolution", FIELD(output.width), FIELD(output.height),
                   "[width, height]", "pixels", kMinPixels, kMaxPixels, "size of the frames",
                   ", e.g. [1280, 720]", "in pixels"),
      choice("output.colour_by", FIELD(output.colour_by), kColourNames,
             "particle colour: tracer group, speed or vertical velocity"),
      choice("output.view", FIELD(output.view), kViewNames,
             "lab: the column drawn tilted, gravity down the picture; column: upright"),
      boolean("output.voidage_map", FIELD(output.voidage_map),
              "draw the gas void-fraction map beside the particles"),
      number("output.view_height", FIELD(output.view_height), "m", non_negative,
             "height of the column drawn in frames and the UI, from the distributor (the "
             "freeboard above is left out)",
             "; 0 = the whole column"),
      number("output.bubble_eps", FIELD(output.bubble_eps), "-", fraction_open,
             "void fraction of the bubble outlines and the tracked bubbles (bubbles.csv)",
             ", or 0 for no bubble outlines or tracking", zero),
      number("output.slice_x", FIELD(output.slice_x), "m", non_negative,
             "the 3-D gas shown in the void maps, tracked for bubbles and written to the gas "
             "files: the slice of cells through X = slice_x",
             ", or < 0 for the depth average", negative),
      boolean("output.movie", FIELD(output.movie),
              "assemble the frames into movie.mp4 with ffmpeg when it is installed"),
      integer("output.movie_fps", FIELD(output.movie_fps), "-", 1, 120,
              "frames per second of the movie"),
      choice("output.backend", FIELD(output.backend), kBackendNames, "headless GL"),
      choice("output.vtk_compression", FIELD(output.vtk_compression), kCompressionNames,
             "compression of the ParaView files: zlib (smallest), lz4 (about as fast as none)"),
      choice("output.particle_format", FIELD(output.particle_format), kParticleFormatNames,
             "particle files: vtu (unstructured grid, as LIGGGHTS and Lethe write) or vtp"),
  };
}

// The paper's experiments on this bed.
std::vector<Parameter> experiment_keys() {
  return {
      // [experiment]
      number_list("experiment.angles", FIELD(experiment.angles), "degrees", 1, angle,
                  "the angles the experiments sweep (--angles overrides)"),
      number("experiment.velocity", FIELD(experiment.velocity), "m/s", positive_velocity,
             "the runs at the bubbling velocity: bubbles, profiles, fraction, mixing"),
      number("experiment.warmup", FIELD(experiment.warmup), "s", non_negative,
             "after the gas goes on, left out of the time averages"),
      number("experiment.duration", FIELD(experiment.duration), "s", positive,
             "time-averaged after the warm-up"),
      number("experiment.sample_every", FIELD(experiment.sample_every), "s", positive,
             "between analysed snapshots; at most half of duration"),
      integer("experiment.seeds", FIELD(experiment.seeds), "-", 1, 100,
              "pourings per angle for mixing (particles.seed, +1, ...)", " pourings per angle"),
      number("experiment.fluidize_velocity", FIELD(experiment.fluidize_velocity), "m/s",
             positive_velocity, "the u_mf sweep first loosens the settled bed at this velocity"),
      number("experiment.fluidize_time", FIELD(experiment.fluidize_time), "s", non_negative,
             "... for this long"),
      number("experiment.gas_ramp", FIELD(experiment.gas_ramp), "s", non_negative,
             "every experiment's gas comes on as a linear ramp from 0 over this time (the u_mf "
             "sweep's before its fluidizing hold, a bubbling run's inside its warm-up)",
             "; 0 = a step"),
      number_list("experiment.umf_levels", FIELD(experiment.umf_levels), "m/s", 4, inlet,
                  "the u_mf sweep's levels, held from high to low"),
      number("experiment.umf_hold", FIELD(experiment.umf_hold), "s", positive,
             "each level is held this long (> umf_skip)"),
      number("experiment.umf_skip", FIELD(experiment.umf_skip), "s", non_negative,
             "... its first part discarded (the transient after the step)"),
      integer("experiment.umf_seeds", FIELD(experiment.umf_seeds), "-", 1, 100,
              "pourings per angle for the u_mf sweep (particles.seed, +1, ...): its spread is "
              "part of u_mf's error bar",
              " pourings per angle"),
      text("experiment.ladder_bed", FIELD(experiment.ladder_bed), "a case file, or \"\"",
           "`fluidbed precision` runs the presets on this bed and every other knob's ladder on "
           "that case's bed, tilted to this case's angle (\"\": all on this bed); relative to "
           "the case's folder"),
  };
}

std::vector<Parameter> make_table() {
  std::vector<Parameter> t;
  for (auto keys : {bed_keys, gas_keys, run_keys, experiment_keys}) {
    std::vector<Parameter> section = keys();
    t.insert(t.end(), std::make_move_iterator(section.begin()),
             std::make_move_iterator(section.end()));
  }
  // Written back as resolved: a gas.cell_size was turned into gas.cells, a fidelity's dt is its
  // own, and a schedule replaces the constant velocity.
  for (Parameter& p : t) {
    if (p.path == "gas.cell_size") p.write = [](const Case&) { return std::string("0.0"); };
    if (p.path == "time.dt")
      p.write = [](const Case& c) {
        return format_double(c.time.fidelity == Fidelity::custom ? c.time.dt : 0.0);
      };
    // Unset, it is left out of the resolved case (a study's units hash that text).
    if (p.path == "experiment.ladder_bed")
      p.write = [](const Case& c) {
        return c.experiment.ladder_bed.empty() ? std::string() : quote(c.experiment.ladder_bed);
      };
    if (p.path == "inlet.velocity")
      p.write = [](const Case& c) {
        return c.inlet.schedule.empty() ? format_double(c.inlet.velocity) : std::string();
      };
  }
  const auto pair_up = [&t](std::string_view a, std::string_view b) {
    for (Parameter& p : t) {
      if (p.path == a) p.alternative = std::string(b.substr(b.find('.') + 1));
      if (p.path == b) p.alternative = std::string(a.substr(a.find('.') + 1));
    }
  };
  pair_up("inlet.velocity", "inlet.schedule");
  pair_up("gas.cells", "gas.cell_size");
  return t;
}

#undef FIELD

}  // namespace

const std::vector<Parameter>& parameter_table() {
  static const std::vector<Parameter> table = make_table();
  return table;
}

std::vector<std::pair<std::string_view, std::vector<std::string_view>>> known_sections() {
  std::vector<std::pair<std::string_view, std::vector<std::string_view>>> sections;
  for (const Parameter& p : parameter_table()) {
    if (sections.empty() || sections.back().first != p.section())
      sections.push_back({p.section(), {}});
    sections.back().second.push_back(p.key());
  }
  return sections;
}

std::string_view alternative_of(std::string_view path) {
  for (const Parameter& p : parameter_table())
    if (p.path == path) return p.alternative;
  return {};
}

void read_values(CaseReader& in, Case& setup) {
  for (const Parameter& p : parameter_table()) p.read(in, setup);
}

}  // namespace casefile

// --- The public view ---

std::vector<ParameterInfo> parameter_list() {
  const Case defaults;
  std::vector<ParameterInfo> list;
  for (const casefile::Parameter& p : casefile::parameter_table()) {
    std::string value = p.write(defaults);
    // Empty: an alternative's key (it sets this one), or an optional string left unset.
    if (value.empty()) value = p.alternative.empty() ? "\"\"" : "-";
    list.push_back({p.path, p.type, value, p.unit, p.allowed, p.doc});
  }
  return list;
}

std::string parameter_table_markdown() {
  std::string out =
      "| key | type | default | unit | allowed | meaning |\n|---|---|---|---|---|---|\n";
  const auto cell = [](const std::string& text) {
    std::string escaped;
    for (const char c : text) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
    return escaped;
  };
  for (const ParameterInfo& p : parameter_list()) {
    out += "| `" + p.key + "` | " + cell(p.type) + " | `" + cell(p.default_value) + "` | " +
           cell(p.unit) + " | " + cell(p.allowed) + " | " + cell(p.doc) + " |\n";
  }
  return out;
}

}  // namespace sim
