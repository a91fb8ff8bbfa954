// Rules between case keys and on the derived numbers: what a single key's range (the parameter
// table, sim/case/parameters.cpp) cannot say. A rule on a key already refused is skipped: its
// value in the case is then the default, not the file's.
#include "sim/case/validate.h"

#include "sim/case/format.h"
#include "sim/case/names.h"
#include "sim/case/parameter_table.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

namespace sim::casefile {

double cell_count(double length, double size) { return std::max(1.0, std::round(length / size)); }

namespace {

// The gas grid (gas.cells / gas.cell_size), the inlet against gas.model, and the cells against
// the particle size. Resolves gas.cell_size > 0 into gas.cells_y / cells_z.
void validate_gas(CaseReader& in, Case& setup) {
  const auto good = [&in](std::initializer_list<std::string_view> paths) {
    return std::none_of(paths.begin(), paths.end(),
                        [&in](std::string_view p) { return in.bad(p); });
  };
  GasConfig& gas = setup.gas;
  const ColumnConfig& column = setup.column;
  const InletConfig& inlet = setup.inlet;
  const bool size_given = good({"gas.cell_size"}) && gas.cell_size > 0;

  // The grid: either gas.cells or gas.cell_size > 0, not both.
  bool grid_ok = good({"gas.cells", "gas.cell_size"});
  if (grid_ok && size_given && in.given("gas.cells")) {
    in.problem("gas.cell_size",
               "conflicts with gas.cells = " + in.written("gas.cells") +
                   "; give one of them (gas.cell_size = 0 uses gas.cells)",
               in.got("gas.cell_size", gas.cell_size));
    grid_ok = false;
  }
  if (grid_ok && size_given) {
    if (!good({"column.width", "column.height"})) {
      grid_ok = false;
    } else {
      const double ny = cell_count(column.width, gas.cell_size);
      const double nz = cell_count(column.height, gas.cell_size);
      if (gas.cell_size > std::min(column.width, column.height)) {
        in.problem("gas.cell_size",
                   "is larger than the column (column.width = " + format_double(column.width) +
                       " m, column.height = " + format_double(column.height) +
                       " m); use at most the smaller, or gas.cells",
                   in.got("gas.cell_size", gas.cell_size));
        grid_ok = false;
      } else if (ny > kMaxGasCells || nz > kMaxGasCells) {
        in.problem("gas.cell_size",
                   "gives " + format_sig(ny, 6) + " x " + format_sig(nz, 6) +
                       " cells (W/size x H/size); at most " + std::to_string(kMaxGasCells) +
                       " each way, use a larger gas.cell_size",
                   in.got("gas.cell_size", gas.cell_size));
        grid_ok = false;
      } else {
        gas.cells_y = static_cast<int>(ny);
        gas.cells_z = static_cast<int>(nz);
      }
    }
  }

  // The inlet: a velocity or a schedule, and either needs the coupled gas.
  const bool has_schedule = good({"inlet.schedule"}) && !inlet.schedule.empty();
  if (has_schedule && in.given("inlet.velocity") && good({"inlet.velocity"})) {
    in.problem("inlet.velocity",
               "conflicts with inlet.schedule, which sets U(t); remove one of them",
               in.got("inlet.velocity", inlet.velocity));
  }
  if (good({"gas.model"}) && gas.model == GasModel::none) {
    const std::string none = " with gas.model = \"none\"";
    if (good({"inlet.velocity"}) && inlet.velocity > 0) {
      in.problem("inlet.velocity", "needs gas.model = \"coupled\"",
                 in.got("inlet.velocity", inlet.velocity) + none);
    }
    if (has_schedule) {
      const std::size_t n = inlet.schedule.size();
      in.problem("inlet.schedule", "needs gas.model = \"coupled\"",
                 std::to_string(n) + (n == 1 ? " point" : " points") + none);
    }
  }

  // A slice through the depth: the 3-D gas has one, inside the column.
  if (in.good({"output.slice_x", "gas.cells"}) && setup.output.slice_x >= 0) {
    if (gas.cells_x < 2)
      in.problem("output.slice_x",
                 "needs the 3-D gas (gas.cells = [nx, ny, nz] with nx >= 2); the depth-averaged "
                 "gas has no slices, use output.slice_x = -1",
                 in.got("output.slice_x", setup.output.slice_x));
    else if (in.good({"column.depth"}) && setup.output.slice_x > column.depth)
      in.problem("output.slice_x",
                 "lies outside the column (column.depth = " + format_double(column.depth) +
                     " m); use 0..depth, or -1 for the depth average",
                 in.got("output.slice_x", setup.output.slice_x));
  }

  // The 3-D gas: a bounded number of cells (memory: about 0.3 kB each).
  const double cells3 = static_cast<double>(gas.cells_x) * gas.cells_y * gas.cells_z;
  if (grid_ok && gas.cells_x > 1 && cells3 > kMaxGasCells3) {
    in.problem("gas.cells",
               "gives " + format_sig(cells3, 6) + " cells; the 3-D gas takes at most " +
                   format_sig(kMaxGasCells3, 6) + ", use fewer cells",
               in.written("gas.cells"));
    grid_ok = false;
  }

  // Cells larger than a particle (docs/model.md section 3), for the coupled gas.
  if (gas.model != GasModel::coupled || !grid_ok ||
      !good({"gas.model", "column.width", "column.height", "particles.diameter"})) {
    return;
  }
  const double diameter = setup.particles.diameter;
  const std::string key = size_given ? "gas.cell_size" : "gas.cells";
  const std::string particle =
      " is smaller than a particle (" + format_mm(diameter) +
      "); cells must be larger than a particle (docs/model.md section 3); ";
  constexpr double kSlack = 1e-12;  // W/ny may miss d_p by a rounding error when they are equal
  struct Direction {
    double length;
    int cells;
    const char* name;
  };
  std::string smallest;
  double size_needed = 0;  // the least gas.cell_size that makes every cell large enough
  std::vector<Direction> directions = {{column.width, gas.cells_y, "across W"},
                                       {column.height, gas.cells_z, "along H"}};
  if (gas.cells_x > 1)
    directions.insert(directions.begin(), {column.depth, gas.cells_x, "through D"});
  for (const Direction& dir : directions) {
    const double cell = dir.length / dir.cells;
    if (cell >= diameter * (1 - kSlack)) continue;
    const double most = std::floor(dir.length / diameter * (1 + kSlack));
    if (!size_given) {
      in.problem(key,
                 "a cell of " + format_mm(cell) + particle + "use at most " + format_sig(most, 6) +
                     " cells " + dir.name,
                 in.given(key) ? in.written(key)
                               : "[" + std::to_string(gas.cells_y) + ", " +
                                     std::to_string(gas.cells_z) + "], the default");
    } else {
      // round(L/size) <= most needs L/size < most + 1/2: a size above L / (most + 1/2).
      size_needed = std::max(size_needed, ceil_two_digits(dir.length / (most + 0.5) * 1.001));
      if (smallest.empty()) smallest = format_mm(cell);
    }
  }
  if (size_given && !smallest.empty()) {
    in.problem(key,
               "a cell of " + smallest + particle + "use a gas.cell_size of at least " +
                   format_mm(size_needed),
               in.written(key));
  }
}

// A jet's extent through the depth (x_center, x_width): the 3-D gas, inside [0, D], a cell wide.
void validate_jet_depth(CaseReader& in, const Case& setup, const InletJet& jet,
                        const std::string& path) {
  constexpr double kSlack = 1e-9;  // m
  const double depth = setup.column.depth;
  if (setup.gas.cells_x < 2) {
    in.problems.push_back(path +
                          ".x_width: an orifice narrower than the depth needs the 3-D gas "
                          "(gas.cells = [nx, ny, nz] with nx >= 2); use x_width = 0 for "
                          "the whole depth");
    return;
  }
  const double x0 = jet.x_center - 0.5 * jet.x_width, x1 = jet.x_center + 0.5 * jet.x_width;
  if (x0 < -kSlack || x1 > depth + kSlack) {
    in.problems.push_back(path + ": the orifice [" + format_sig(x0, 4) + ", " + format_sig(x1, 4) +
                          "] m through the depth leaves [0, " + format_sig(depth, 4) +
                          "] m (column.depth); move x_center or narrow x_width");
  }
  const double dx = depth / setup.gas.cells_x;
  if (jet.x_width < dx * (1 - kSlack)) {
    in.problems.push_back(path + ".x_width: " + format_mm(jet.x_width) +
                          " is narrower than a gas cell (" + format_mm(dx) +
                          " through D); use an x_width >= " + format_mm(dx) +
                          " or more gas.cells through the depth");
  }
}

// The orifices: the coupled gas, inside the distributor, at least one gas cell wide (a narrower
// jet would be spread over the cell it sits in: its velocity there would be lower than given).
void validate_jets(CaseReader& in, const Case& setup) {
  const std::vector<InletJet>& jets = setup.inlet.jets;
  if (jets.empty() || !in.good({"inlet.jets", "gas.model"})) return;
  if (setup.gas.model != GasModel::coupled) {
    in.problem("inlet.jets", "needs gas.model = \"coupled\"",
               std::to_string(jets.size()) + " jets with gas.model = \"none\"");
    return;
  }
  if (!in.good({"column.width", "gas.cells", "gas.cell_size"}) || setup.gas.cells_y <= 0) return;
  const double width = setup.column.width, dy = width / setup.gas.cells_y;
  constexpr double kSlack = 1e-9;  // m: a jet flush with a wall, written with rounding
  for (std::size_t i = 0; i < jets.size(); ++i) {
    const InletJet& jet = jets[i];
    const std::string path = "inlet.jets[" + std::to_string(i) + "]";
    const double y0 = jet.center - 0.5 * jet.width, y1 = jet.center + 0.5 * jet.width;
    if (y0 < -kSlack || y1 > width + kSlack) {
      in.problems.push_back(path + ": the orifice [" + format_sig(y0, 4) + ", " +
                            format_sig(y1, 4) + "] m leaves the distributor [0, " +
                            format_sig(width, 4) +
                            "] m (column.width); move center or narrow width");
    }
    if (jet.width < dy * (1 - kSlack)) {
      in.problems.push_back(path + ".width: " + format_mm(jet.width) +
                            " is narrower than a gas cell (" + format_mm(dy) +
                            " across W); the gas would spread it over the cell; use a width >= " +
                            format_mm(dy) + " or more gas.cells across");
    }
    if (jet.x_width > 0) validate_jet_depth(in, setup, jet, path);
  }
}

// A problem for `path` unless the rule holds or the key was refused already.
void require(CaseReader& in, std::string_view path, bool ok, std::string_view message, double got) {
  if (!ok && !in.bad(path)) in.problem(path, message, in.got(path, got));
}

// The key that sets the contact's stiffness, and its value in words ("contact.stiffness 800 N/m").
std::string stiffness_key(const Case& setup) {
  return setup.contact.model == ContactModel::hertz ? "contact.youngs_modulus"
                                                    : "contact.stiffness";
}
std::string stiffness_words(const Case& setup) {
  return setup.contact.model == ContactModel::hertz
             ? "contact.youngs_modulus " + format_sig(setup.contact.youngs_modulus, 3) + " Pa"
             : "contact.stiffness " + format_sig(setup.contact.stiffness, 3) + " N/m";
}

// The contact law's keys: Hertz-Mindlin needs E; the linear law reads none of its keys.
void validate_contact_model(CaseReader& in, const Case& setup) {
  if (!in.good({"contact.model"})) return;
  const ContactConfig& c = setup.contact;
  constexpr std::string_view kHertzOnly[] = {"contact.youngs_modulus",
                                             "contact.wall_youngs_modulus", "contact.wall_poisson",
                                             "contact.reference_speed"};
  if (c.model == ContactModel::linear) {
    for (std::string_view key : kHertzOnly)
      if (in.given(key))
        in.warnings.push_back(std::string(key) +
                              ": not used by contact.model = \"linear\" (the spring is "
                              "contact.stiffness); set contact.model = \"hertz\" to use it");
    return;
  }
  if (in.given("contact.stiffness"))
    in.warnings.push_back(
        "contact.stiffness: not used by contact.model = \"hertz\" (its stiffness follows "
        "contact.youngs_modulus and the overlap)");
  require(in, "contact.youngs_modulus", c.youngs_modulus > 0,
          "is needed by contact.model = \"hertz\": E of the particles in Pa (glass 6.3e10; DEM "
          "beds often soften it to 1e6-1e8 Pa, which lengthens the contacts as E^-2/5)",
          c.youngs_modulus);
}

// Rules between two keys.
void validate_pairs(CaseReader& in, Case& setup) {
  const auto require = [&in](std::string_view path, bool ok, std::string_view message, double got) {
    casefile::require(in, path, ok, message, got);
  };
  const auto good = [&in](std::initializer_list<std::string_view> paths) { return in.good(paths); };
  const ColumnConfig& column = setup.column;
  const ParticlesConfig& particles = setup.particles;

  if (good({"column.depth", "particles.diameter"})) {
    require("column.depth", column.depth >= particles.diameter,
            "must be at least 1.0 particle diameter (particles.diameter = " +
                format_double(particles.diameter) + " m)",
            column.depth);
  }
  if (good({"column.width", "particles.diameter"})) {
    require("column.width", column.width >= particles.diameter,
            "must be at least 1.0 particle diameter (particles.diameter = " +
                format_double(particles.diameter) + " m)",
            column.width);
  }
  if (good({"particles.density", "gas.density"})) {
    require("particles.density", particles.density > setup.gas.density,
            "must be greater than gas.density = " + format_double(setup.gas.density) +
                " kg/m^3, or the particles float",
            particles.density);
  }
  validate_contact_model(in, setup);
  validate_gas(in, setup);
  validate_jets(in, setup);
  if (!setup.particles.from.empty() && good({"particles.from"})) {
    const std::filesystem::path from(setup.particles.from);
    const std::string extension = from.extension().string();
    std::error_code error;
    if (extension != ".fbck" && extension != ".csv") {
      in.problem("particles.from",
                 "must be a checkpoint (.fbck) or a particle CSV (.csv); for a ParaView file use "
                 "`fluidbed run CASE --from FILE`",
                 quote(setup.particles.from));
    } else if (!std::filesystem::is_regular_file(from, error)) {
      in.problem("particles.from", "no such file (relative paths start at the case file's folder)",
                 quote(setup.particles.from));
    }
  }
  if (!setup.experiment.ladder_bed.empty() && good({"experiment.ladder_bed"})) {
    const std::filesystem::path bed(setup.experiment.ladder_bed);
    std::error_code error;
    if (bed.extension() != ".toml")
      in.problem("experiment.ladder_bed", "must be a case file (.toml)",
                 quote(setup.experiment.ladder_bed));
    else if (!std::filesystem::is_regular_file(bed, error))
      in.problem("experiment.ladder_bed",
                 "no such file (relative paths start at the case file's folder)",
                 quote(setup.experiment.ladder_bed));
  }
  if (good({"fill.rest_velocity", "fill.max_velocity"})) {
    require("fill.max_velocity", setup.fill.max_velocity >= setup.fill.rest_velocity,
            "must be >= fill.rest_velocity = " + format_double(setup.fill.rest_velocity) + " m/s",
            setup.fill.max_velocity);
  }
  const ExperimentConfig& experiment = setup.experiment;
  if (good({"experiment.sample_every", "experiment.duration"}))
    require("experiment.sample_every", experiment.sample_every <= 0.5 * experiment.duration,
            "must be <= half of experiment.duration = " + format_double(experiment.duration) +
                " s (at least two averaged snapshots)",
            experiment.sample_every);
  if (good({"experiment.umf_hold", "experiment.umf_skip"}))
    require("experiment.umf_hold", experiment.umf_hold > experiment.umf_skip,
            "must be > experiment.umf_skip = " + format_double(experiment.umf_skip) +
                " s (something left to average)",
            experiment.umf_hold);
  if (good({"experiment.gas_ramp", "experiment.warmup"}))
    require("experiment.gas_ramp", experiment.gas_ramp <= experiment.warmup,
            "must be <= experiment.warmup = " + format_double(experiment.warmup) +
                " s (a bubbling run averages only after its gas is fully on)",
            experiment.gas_ramp);
  if (good({"output.every", "time.end"})) {
    require("output.every", setup.output.every <= setup.time.end,
            "must be <= time.end = " + format_double(setup.time.end) + " s", setup.output.every);
  }
  if (good({"output.view_height", "column.height"})) {
    require("output.view_height", setup.output.view_height <= column.height,
            "must be <= column.height = " + format_double(column.height) +
                " m (0 draws the whole column)",
            setup.output.view_height);
  }
  for (const auto& [path, every] :
       {std::pair<std::string_view, double>{"output.frame_every", setup.output.frame_every},
        {"output.vtk_every", setup.output.vtk_every}}) {
    if (good({path, "time.end"})) {
      require(path, every <= setup.time.end,
              "must be <= time.end = " + format_double(setup.time.end) + " s; 0 = none", every);
    }
  }
}

// time.dt against time.fidelity: a dt > 0 alone selects "custom".
void validate_time_step(CaseReader& in, Case& setup) {
  if (!in.good({"time.dt", "time.fidelity"})) return;
  {
    const bool fidelity_given = in.given("time.fidelity");
    if (setup.time.dt > 0 && !fidelity_given) setup.time.fidelity = Fidelity::custom;
    if (setup.time.fidelity == Fidelity::custom) {
      require(in, "time.dt", setup.time.dt > 0, "time.fidelity = \"custom\" needs time.dt > 0 s",
              setup.time.dt);
    } else if (setup.time.dt > 0) {
      require(
          in, "time.dt", false,
          "conflicts with time.fidelity = " + quote(name_of(kFidelityNames, setup.time.fidelity)) +
              ", which chooses dt itself; remove one of them, or set time.fidelity = "
              "\"custom\"",
          setup.time.dt);
    }
  }
}

// The upper end of the Rayleigh criterion dt <= 0.1-0.3 T_R.
constexpr double kRayleighShare = 0.3;
// The largest gas convection CFL (the bound (U_max/eps_floor) dt_gas / cell) measured to hold a
// bubbling bed: the stability map's runs at <= 0.53 ended ok; the paper's bed at 4 m/s blew up at
// 0.67 in 5 of 5 runs (docs/model.md section 7). Between it and 1 `check` warns.
constexpr double kGasCflMeasured = 0.55;

// The rotational mode (a warning: the paper's own dt loses it, and its runs stay runnable) and
// the gas convection's CFL limit (a refusal).
void validate_rotation_and_cfl(CaseReader& in, const Case& setup, const Derived& d) {
  if (const int cores = std::max(1, omp_get_num_procs()); setup.numerics.threads > cores)
    in.warnings.push_back("numerics.threads: " + std::to_string(setup.numerics.threads) +
                          " threads on " + std::to_string(cores) + " cores; the run uses " +
                          std::to_string(cores) + " (more only wait on each other)");
  if (d.dt > d.rotational_limit && d.rotational_limit > 0) {
    in.warnings.push_back(
        "time.dt: " + format_sig(d.dt, 3) +
        " s leaves the rotational mode of a particle held by 6 "
        "tangential springs unresolved (omega_rot dt = " +
        format_sig(d.rotational_omega_dt, 3) + " > " +
        format_sig(d.rotational_omega_dt * d.rotational_limit / d.dt, 3) +
        ", velocity Verlet's limit for this mode with its tangential dashpot): only Coulomb "
        "sliding holds it. Measured at the paper's dt on the 1 m reconstruction with Mindlin's k_t "
        "(30 deg, 2 pourings, "
        "docs/precision/default_30): the settled bed spins with 5x its translational energy "
        "(0.4x at t_c/20) and packs 10% denser and 10% lower (0.344 against 0.382 m). For "
        "settled-bed numbers use time.dt <= " +
        format_sig(floor_two_digits(d.rotational_limit), 2) + " s or time.fidelity = \"resolved\"");
  }
  // The Rayleigh criterion of Hertz DEM, dt <= 0.1-0.3 T_R (T_R: the time a surface wave takes to
  // cross a particle), beside the contact's own limits above.
  if (d.rayleigh_time > 0 && d.dt > kRayleighShare * d.rayleigh_time)
    in.warnings.push_back("time.dt: " + format_sig(d.dt, 3) + " s is " +
                          format_sig(d.dt / d.rayleigh_time, 2) +
                          " Rayleigh times T_R = " + format_sig(d.rayleigh_time, 3) +
                          " s, above the Rayleigh criterion dt <= 0.1-0.3 T_R of Hertz DEM, which "
                          "keeps waves through a packed "
                          "bed's contacts resolved (docs/model.md section 2.7); use time.dt "
                          "<= " +
                          format_sig(floor_two_digits(kRayleighShare * d.rayleigh_time), 2) +
                          " s for numbers from a packed bed");
  if (!in.good({"time.dt", "time.fidelity", "gas.model", "gas.cells", "gas.cell_size",
                "gas.eps_floor", "time.gas_every", "inlet.velocity", "inlet.schedule",
                "inlet.jets"}) ||
      !(d.gas_cfl > kGasCflMeasured)) {
    return;
  }
  // The bound at velocity u, spelled out; and the largest gas_every that keeps a CFL of
  // `per_step` at gas_every = 1 within `limit`.
  const auto bound_at = [&](double u) {
    return "(U_max " + format_sig(u, 3) + " m/s / gas.eps_floor " +
           format_sig(setup.gas.eps_floor, 2) + " x dt_gas " + format_sig(d.dt * d.gas_every, 3) +
           " s / cell " + format_mm(d.gas_cell_min) + ")";
  };
  const auto most_gas_every = [](double limit, double per_step) {
    return static_cast<long long>(std::floor(limit / per_step));
  };
  const double per_gas_step = d.gas_cfl / d.gas_every;  // CFL at gas_every = 1
  if (!(d.gas_cfl > 1)) {
    // The warning takes the sustained velocity (inlet.velocity, the schedule's largest): an
    // orifice's jets are brief and local (cases/bubble_injection ran at a jet CFL of 0.85).
    const double sustained = d.gas_cfl * d.inlet_velocity_max / d.gas_cfl_velocity;
    if (!(sustained > kGasCflMeasured)) return;
    const long long most = most_gas_every(kGasCflMeasured, sustained / d.gas_every);
    in.warnings.push_back(
        "time.gas_every: gas convection CFL " + format_sig(sustained, 3) +
        " at U = " + format_sig(d.inlet_velocity_max, 3) + " m/s " +
        bound_at(d.inlet_velocity_max) + " is above " + format_sig(kGasCflMeasured, 2) +
        ", the largest measured to hold a bubbling bed: the paper's bed at 4-4.5 m/s blew up in "
        "5 of 5 runs at CFL 0.60-0.67 (a gas step of 4.48e-4 s, with DEM steps of t_c/5 and "
        "t_c/10 alike) and ran at 0.40-0.45 (docs/model.md section 7)" +
        (most >= 1 ? "; use time.gas_every <= " + std::to_string(most)
                   : "; use a smaller time.dt or larger gas cells"));
    return;
  }
  const std::string cfl =
      "gas convection CFL " + format_sig(d.gas_cfl, 3) + " > 1 " + bound_at(d.gas_cfl_velocity);
  if (per_gas_step <= 1) {
    const long long most = most_gas_every(1, per_gas_step);
    std::string got = std::to_string(setup.time.gas_every);
    if (setup.time.gas_every == 0)
      got += ": " + std::to_string(d.gas_every) +
             " chosen by time.fidelity = " + quote(name_of(kFidelityNames, setup.time.fidelity));
    in.problem("time.gas_every", cfl + "; use time.gas_every <= " + std::to_string(most), got);
  } else {
    in.problem("time.dt",
               cfl +
                   " even with a gas step every DEM step; lower the velocity, use "
                   "larger gas cells or time.dt <= " +
                   format_sig(floor_two_digits(d.dt / per_gas_step), 2) + " s",
               format_sig(d.dt, 3) + " s in use");
  }
}

// A bed the gas holds against the lid must not overlap it by more than kLidOverlapLimit
// (Derived::lid_overlap): there the drag compresses the plug, its void fraction falls, the drag
// rises, and at the paper's dt the overlap ran away to the 0.5 d blow-up limit.
// Above Derived::impact_velocity a plug the gas throws at the lid can strike it hard enough to
// blow the run up (a warning: a plug slows as it rises and opens, and short or tall runs hold).
void validate_lid_load(CaseReader& in, const Case& setup, const Derived& d) {
  if (!in.good({"gas.model", "inlet.velocity", "inlet.schedule", "contact.stiffness",
                "contact.model", "contact.youngs_modulus", "contact.wall_youngs_modulus",
                "contact.wall_poisson", "particles.count", "particles.diameter",
                "particles.density", "gas.density", "gas.viscosity", "column.width", "column.depth",
                "column.angle_deg"}) ||
      setup.gas.model != GasModel::coupled) {
    return;
  }
  const bool scheduled = !setup.inlet.schedule.empty();
  const std::string key = scheduled ? "inlet.schedule" : "inlet.velocity";
  const double u_max = d.inlet_velocity_max;
  if (plug_can_strike_lid(d)) {
    in.warnings.push_back(
        key + ": U_max " + format_sig(u_max, 3) + " m/s is above " +
        format_sig(d.impact_velocity, 3) +
        " m/s, the speed at which a particle striking a wall overlaps it by 0.5 d on " +
        stiffness_words(setup) +
        "; a plug the gas lifts rises at up to U and can strike the lid so: measured on "
        "tests/cases/precision (300 particles, 0.3 m column) at 14.6 m/s the plug struck the lid "
        "at 5.9 m/s and the run blew up 0.07 s after gas-on; cases/demo at 7.5 m/s rose at 4.9 "
        "m/s (docs/model.md section 2.6). Lower U, use a stiffer " +
        stiffness_key(setup) + " or a taller column");
  }
  if (!(d.lid_overlap > kLidOverlapLimit)) return;
  in.problem(key,
             "a bed the gas holds against the lid at U_max " + format_sig(u_max, 3) +
                 " m/s would overlap it by " + format_sig(d.lid_overlap, 2) +
                 " d (Ergun's drag through the settled bed less its weight, on " +
                 stiffness_words(setup) + "), more than " + format_sig(kLidOverlapLimit, 2) +
                 " d: measured on cases/demo, such runs blew up at the 0.5 d overlap limit at the "
                 "paper's dt and overlapped by 0.34-0.42 d at t_c/20 "
                 "(docs/model.md section 2.6); use U <= " +
                 format_sig(floor_two_digits(d.lid_velocity_limit), 2) + " m/s or a stiffer " +
                 stiffness_key(setup),
             scheduled ? "largest " + format_sig(d.gas_cfl_velocity, 3) + " m/s"
                       : in.got(key, setup.inlet.velocity));
}

// Rules on the derived numbers (stability, output cadence against dt, the bed in the column), only
// when every value they use was accepted.
void validate_derived(CaseReader& in, const Case& setup) {
  if (!in.good({"particles.count", "particles.diameter", "particles.density", "contact.stiffness",
                "contact.model", "contact.youngs_modulus", "contact.wall_youngs_modulus",
                "contact.wall_poisson", "contact.reference_speed", "contact.restitution",
                "contact.poisson", "contact.wall_restitution", "gas.density", "column.width",
                "column.depth", "column.height", "column.angle_deg", "time.dt", "time.fidelity"})) {
    return;
  }
  Case trial = setup;
  derive(trial);
  const Derived& d = trial.derived;
  const ColumnConfig& column = setup.column;
  const ParticlesConfig& particles = setup.particles;
  const std::string stiffness = stiffness_key(setup);
  if (!(d.stability_limit > 1e-12) || !std::isfinite(d.stability_limit)) {
    in.problem(
        stiffness,
        "gives a contact time of " + format_sig(d.contact_time_pp, 2) +
            " s, too short to integrate (stability limit " + format_sig(d.stability_limit, 2) +
            " s); use a softer " + stiffness,
        in.got(stiffness, setup.contact.model == ContactModel::hertz ? setup.contact.youngs_modulus
                                                                     : setup.contact.stiffness));
  } else if (d.dt > d.stability_limit) {
    const std::string limit =
        format_sig(d.stability_limit, 2) +
        (d.pressed_stiffness > d.k_n
             ? " s (a bed the gas presses on the lid at U_max " +
                   format_sig(d.inlet_velocity_max, 3) + " m/s stiffens its Hertz contacts to " +
                   format_sig(d.pressed_stiffness, 3) + " N/m, from " + format_sig(d.k_n, 3) +
                   " N/m)"
             : std::string(" s"));
    const std::string suggestion = format_sig(floor_two_digits(d.stability_limit), 2);
    if (setup.time.fidelity == Fidelity::custom) {
      in.problem("time.dt", format_sig(d.dt, 3) + " s is above the stability limit " + limit +
                                " of this contact law in a packed bed; use <= " + suggestion +
                                " s or time.fidelity = \"resolved\" (and no time.dt)");
    } else {
      in.problem("time.fidelity",
                 quote(name_of(kFidelityNames, setup.time.fidelity)) + " uses dt = " +
                     format_sig(d.dt, 3) + " s, above the stability limit " + limit +
                     " of this contact law in a packed bed; use time.fidelity = \"resolved\", "
                     "a softer " +
                     stiffness + ", or time.dt <= " + suggestion + " s");
    }
  }
  validate_rotation_and_cfl(in, setup, d);
  validate_lid_load(in, setup, d);
  constexpr double kMostSteps = 1e12;  // ~30 years of one core at the default bed's speed
  if (d.dt > 0 && setup.time.end / d.dt > kMostSteps && !in.bad("time.end")) {
    in.problem("time.end",
               "is " + format_sig(setup.time.end / d.dt, 3) +
                   " time steps of dt = " + format_sig(d.dt, 3) +
                   " s, more than 1e12 (the step count would overflow); "
                   "use time.end <= " +
                   format_sig(floor_two_digits(kMostSteps * d.dt), 2) + " s",
               in.got("time.end", setup.time.end));
  }
  // Frames and ParaView files at most once per step.
  const std::string step_in_use =
      "the time step dt = " + format_sig(d.dt, 3) + " s (" +
      (setup.time.fidelity == Fidelity::custom
           ? std::string("time.dt")
           : "time.fidelity = " + quote(name_of(kFidelityNames, setup.time.fidelity))) +
      ")";
  for (const auto& [path, every] :
       {std::pair<std::string_view, double>{"output.frame_every", setup.output.frame_every},
        {"output.vtk_every", setup.output.vtk_every}}) {
    if (every > 0 && every < d.dt && !in.bad(path)) {
      in.problem(path,
                 "is shorter than " + step_in_use + "; raise " + std::string(path) +
                     " to at least dt = " + format_sig(ceil_two_digits(d.dt), 2) +
                     " s (or 0 for none)",
                 in.got(path, every));
    }
  }
  if (d.expected_bed_height >= column.height) {
    in.problem(
        "particles.count",
        "the settled bed (solid fraction 0.60) would be " + format_sig(d.expected_bed_height, 3) +
            " m high, which does not fit below column.height = " + format_double(column.height) +
            " m; lower particles.count or raise column.height",
        std::to_string(particles.count));
  } else if (!in.bad("fill.packing_fraction")) {
    const double cloud =
        particles.count * d.particle_volume / (column.width * column.depth * column.height);
    if (cloud > setup.fill.packing_fraction) {
      in.problem("fill.packing_fraction",
                 "the poured cloud of particles.count = " + std::to_string(particles.count) +
                     " particles would fill " + format_sig(cloud, 3) +
                     " of the column, more than fill.packing_fraction allows; lower "
                     "particles.count, raise column.height or raise fill.packing_fraction (<= "
                     "0.35)",
                 in.got("fill.packing_fraction", setup.fill.packing_fraction));
    }
  }
}

}  // namespace

void validate(CaseReader& in, Case& setup) {
  validate_pairs(in, setup);  // with the gas grid and inlet rules
  validate_time_step(in, setup);
  validate_derived(in, setup);
}

}  // namespace sim::casefile
