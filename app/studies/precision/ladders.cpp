// The ladders of the speed-against-error study, one function per knob. Every rung is the reference
// case with one change; a rung whose settings equal another's (the reference appears on most
// ladders) is run once by the study.
#include "app/studies/precision/ladders.h"

#include "sim/fidelity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace app::precision {
namespace {

std::string format(const char* fmt, double v) {
  char text[64];
  std::snprintf(text, sizeof text, fmt, v);
  return text;
}

// The --quick study's u_mf sweep: 6 levels of 0.2 s after 0.2 s at the fluidizing velocity (CI:
// the numbers are rough, the machinery is the full study's).
UmfSweep quick_sweep() {
  UmfSweep s = UmfSweep::quick();
  s.fluidize_time = 0.2;
  s.levels = {4.0, 3.0, 2.0, 1.5, 1.0, 0.5};
  s.hold = 0.2;
  s.skip = 0.05;
  s.batches = 4;
  return s;
}

// The Young's modulus whose Hertz contact time (particle-particle, at contact.reference_speed)
// is the linear law's of `linear`.
double hertz_modulus_for(const sim::Case& linear) {
  constexpr double kTrial = 1e7;  // Pa
  sim::Case trial = linear;
  trial.contact.model = sim::ContactModel::hertz;
  trial.contact.youngs_modulus = kTrial;
  sim::derive(trial);
  return kTrial * std::pow(trial.derived.contact_time_pp / linear.derived.contact_time_pp, 2.5);
}

// The linear stiffness whose contact time is that of `hertz` (Hertz-Mindlin, particle-particle).
double linear_stiffness_for(const sim::Case& hertz) {
  constexpr double kTrial = 800;  // N/m
  sim::Case trial = hertz;
  trial.contact.model = sim::ContactModel::linear;
  trial.contact.stiffness = kTrial;
  sim::derive(trial);
  const double ratio = trial.derived.contact_time_pp / hertz.derived.contact_time_pp;
  return kTrial * ratio * ratio;
}

Rung rung(const std::string& knob, std::string label, double value,
          std::function<void(sim::Case&)> apply) {
  Rung r;
  r.knob = knob;
  r.label = std::move(label);
  r.value = value;
  r.apply = std::move(apply);
  return r;
}

// dt as a fraction of the contact time: the paper's 2e-4 s (t_c/3.7), then t_c/5 ... t_c/40.
std::vector<Rung> dt_ladder(const sim::Case& bed, bool quick) {
  const double tc = reference_case(bed).derived.contact_time_pp;
  std::vector<Rung> out;
  Rung paper = rung("dt", "2e-4 s", tc / 2.0e-4, [](sim::Case& c) {
    c.time.fidelity = sim::Fidelity::custom;
    c.time.dt = 2.0e-4;
  });
  paper.paper = true;
  out.push_back(paper);
  const std::vector<double> divisions =
      quick ? std::vector<double>{10, 20} : std::vector<double>{5, 10, 20, 40};
  for (double n : divisions)
    out.push_back(rung("dt", format("t_c/%g", n), n, [tc, n](sim::Case& c) {
      c.time.fidelity = sim::Fidelity::custom;
      c.time.dt = tc / n;
    }));
  out.back().truth = true;
  for (Rung& r : out) r.dem = true;
  return out;
}

// Normal stiffness from the case's down to 1/16 of it, dt = t_c(k)/20 each (the contact time
// grows as 1/sqrt(k)). A Hertz-Mindlin bed scales its Young's modulus by f^(5/4), which scales
// the peak stiffness S_n ~ E^(4/5) by f.
std::vector<Rung> stiffness_ladder(const sim::Case& bed, bool quick) {
  const bool hertz = bed.contact.model == sim::ContactModel::hertz;
  const double k = bed.contact.stiffness, e = bed.contact.youngs_modulus;
  std::vector<Rung> out;
  const std::vector<double> fractions =
      quick ? std::vector<double>{1, 0.25} : std::vector<double>{1, 0.5, 0.25, 0.125, 0.0625};
  for (double f : fractions) {
    const double youngs = e * std::pow(f, 1.25);
    Rung r = hertz ? rung("stiffness", format("E %.3g Pa", youngs), youngs,
                          [youngs](sim::Case& c) { c.contact.youngs_modulus = youngs; })
                   : rung("stiffness", format("%g N/m", k * f), k * f,
                          [k, f](sim::Case& c) { c.contact.stiffness = k * f; });
    r.dem = true;
    r.truth = f == 1;
    r.paper = f == 1;
    out.push_back(r);
  }
  return out;
}

// k_t / k_n: Mindlin's 2(1-nu)/(2-nu) (the paper's) against 2/7 (tangential and normal periods
// matched).
std::vector<Rung> tangential_ladder(const sim::Case& bed, bool) {
  const double nu = bed.contact.poisson;
  Rung mindlin =
      rung("tangential", "Mindlin " + format("%.3f", 2 * (1 - nu) / (2 - nu)),
           2 * (1 - nu) / (2 - nu), [](sim::Case& c) { c.contact.tangential_ratio = 0; });
  mindlin.truth = mindlin.paper = mindlin.dem = true;
  Rung matched = rung("tangential", "2/7", 2.0 / 7.0,
                      [](sim::Case& c) { c.contact.tangential_ratio = 2.0 / 7.0; });
  matched.dem = true;
  return {mindlin, matched};
}

// A model choice: the linear law (the paper's) against Hertz-Mindlin, the other law's stiffness
// chosen for the bed's own contact time at contact.reference_speed (t_c ~ E^-2/5 and ~ k^-1/2
// exactly, so one trial fixes it); the reference's dt = t_c/20 then holds for both. The bed's own
// law is the truth.
std::vector<Rung> contact_ladder(const sim::Case& bed, bool) {
  const sim::Case ref = reference_case(bed);
  const bool hertz_bed = ref.contact.model == sim::ContactModel::hertz;
  const double k = hertz_bed ? linear_stiffness_for(ref) : ref.contact.stiffness;
  const double youngs = hertz_bed ? ref.contact.youngs_modulus : hertz_modulus_for(ref);
  Rung linear =
      rung("contact", format("linear, k_n %.4g N/m", k) + (hertz_bed ? " (t_c matched)" : ""), 0,
           [k](sim::Case& c) {
             c.contact.model = sim::ContactModel::linear;
             c.contact.stiffness = k;
           });
  Rung hertz =
      rung("contact", format("hertz, E %.3g Pa", youngs) + (hertz_bed ? "" : " (t_c matched)"), 1,
           [youngs](sim::Case& c) {
             c.contact.model = sim::ContactModel::hertz;
             c.contact.youngs_modulus = youngs;
           });
  linear.dem = hertz.dem = true;
  (hertz_bed ? hertz : linear).truth = true;
  (hertz_bed ? hertz : linear).paper = true;
  return {linear, hertz};
}

// Gas cells: the case's (the paper's 10 mm), coarser, finer (each cell >= 1 particle diameter).
std::vector<Rung> cells_ladder(const sim::Case& bed, bool quick) {
  const int ny = bed.gas.cells_y, nz = bed.gas.cells_z;
  const double d = bed.particles.diameter;
  std::vector<Rung> out;
  const std::vector<double> factors =
      quick ? std::vector<double>{1, 0.5} : std::vector<double>{1, 0.5, 0.75, 1.5};
  for (double f : factors) {
    const int y = std::max(1, static_cast<int>(std::lround(ny * f)));
    const int z = std::max(1, static_cast<int>(std::lround(nz * f)));
    if (bed.column.width / y < d || bed.column.height / z < d) continue;  // cells below d_p
    const double size = 1e3 * std::min(bed.column.width / y, bed.column.height / z);
    Rung r =
        rung("cells", std::to_string(y) + " x " + std::to_string(z) + format(" (%.1f mm)", size),
             size, [y, z](sim::Case& c) {
               c.gas.cell_size = 0;
               c.gas.cells_y = y;
               c.gas.cells_z = z;
             });
    r.truth = r.paper = f == 1;
    out.push_back(r);
  }
  return out;
}

// A model choice: the depth-averaged gas (the paper's, 1 cell through the depth) against the 3-D
// gas with 2 and 5 cells through it (each >= 1 particle diameter); the finest is the truth.
std::vector<Rung> gas_cells_x_ladder(const sim::Case& bed, bool quick) {
  const double d = bed.particles.diameter, depth = bed.column.depth;
  std::vector<int> counts;
  for (int nx : quick ? std::vector<int>{1, 2} : std::vector<int>{1, 2, 5})
    if (nx == 1 || depth / nx >= d * (1 - 1e-12)) counts.push_back(nx);
  std::vector<Rung> out;
  for (int nx : counts) {
    const std::string label =
        nx == 1 ? "1 (depth-averaged)"
                : std::to_string(nx) + format(" (3-D, %.1f mm)", 1e3 * depth / nx);
    Rung r = rung("gas_cells_x", label, nx, [nx](sim::Case& c) {
      c.gas.cells_x = nx;
      c.output.slice_x = -1;
    });
    r.truth = nx == counts.back();
    r.paper = nx == 1;
    out.push_back(r);
  }
  return out;
}

std::vector<Rung> gas_every_ladder(const sim::Case&, bool quick) {
  std::vector<Rung> out;
  for (int n : quick ? std::vector<int>{1, 3} : std::vector<int>{1, 2, 3, 5, 10}) {
    Rung r = rung("gas_every", std::to_string(n), n, [n](sim::Case& c) { c.time.gas_every = n; });
    r.truth = r.paper = n == 1;
    out.push_back(r);
  }
  return out;
}

// The u_mf sweep: the quick schedule (8 levels of 0.3 s), the case's levels held 0.3 s, as the
// case says, and twice as long (the most converged).
std::vector<Rung> protocol_ladder(const sim::Case& bed, bool quick) {
  const UmfSweep base = quick ? quick_sweep() : UmfSweep::of(bed.experiment);
  std::vector<Rung> out;
  const auto add = [&](const std::string& label, UmfSweep s) {
    Rung r = rung("protocol", label, s.hold, [](sim::Case&) {});
    r.sweep = s;
    r.sweep_only = true;
    out.push_back(r);
  };
  if (!quick) add("quick levels, 0.3 s hold", UmfSweep::quick());
  UmfSweep half = base;
  half.hold = base.hold / 2;
  half.skip = base.skip / 2;
  add(std::to_string(base.levels.size()) + format(" levels, %.2g s hold", half.hold), half);
  add(std::to_string(base.levels.size()) + format(" levels, %.2g s hold", base.hold), base);
  out.back().paper = true;
  if (!quick) {
    UmfSweep twice = base;
    twice.hold = 2 * base.hold;
    twice.skip = 2 * base.skip;
    add(std::to_string(base.levels.size()) + format(" levels, %.2g s hold", twice.hold), twice);
  }
  out.back().truth = true;
  return out;
}

// A model choice, not a fidelity: reported as the model's sensitivity beside the ladders.
std::vector<Rung> drag_ladder(const sim::Case&, bool quick) {
  std::vector<Rung> out;
  const std::vector<std::pair<std::string, sim::DragModel>> laws = {
      {"seed (Ergun / Wen-Yu)", sim::DragModel::seed},
      {"gidaspow", sim::DragModel::gidaspow},
      {"gidaspow-smooth", sim::DragModel::gidaspow_smooth}};
  for (std::size_t i = 0; i < (quick ? 2 : laws.size()); ++i) {
    const sim::DragModel law = laws[i].second;
    Rung r = rung("drag", laws[i].first, static_cast<double>(i),
                  [law](sim::Case& c) { c.gas.drag = law; });
    r.truth = r.paper = i == 0;
    out.push_back(r);
  }
  return out;
}

// The neighbour-list skin changes only when lists are rebuilt, so only the order of sums:
// anything beyond the pouring-to-pouring spread is a fault of the study or the code.
std::vector<Rung> skin_ladder(const sim::Case& bed, bool quick) {
  std::vector<Rung> out;
  const double s0 = bed.numerics.skin;
  for (double s :
       quick ? std::vector<double>{s0, 2 * s0} : std::vector<double>{s0, 0.6 * s0, 2 * s0}) {
    Rung r = rung("skin", format("%.2g d", s), s, [s](sim::Case& c) { c.numerics.skin = s; });
    r.dem = true;
    r.truth = r.paper = s == s0;
    out.push_back(r);
  }
  return out;
}

// The presets of sim/fidelity.h, each as the case would run it (gas_every the preset's).
std::vector<Rung> presets_ladder(const sim::Case&, bool) {
  std::vector<Rung> out;
  for (const sim::FidelityPreset& p : sim::fidelity_presets()) {
    if (p.fidelity == sim::Fidelity::custom) continue;
    const sim::Fidelity f = p.fidelity;
    Rung r =
        rung("presets", std::string(p.name), static_cast<double>(out.size()), [f](sim::Case& c) {
          c.time.fidelity = f;
          c.time.dt = 0;
          c.time.gas_every = 0;
        });
    r.dem = true;
    r.truth = f == sim::Fidelity::resolved;
    r.paper = f == sim::Fidelity::paper;
    out.push_back(r);
  }
  return out;
}

using LadderFn = std::vector<Rung> (*)(const sim::Case&, bool);
const std::vector<std::pair<std::string, LadderFn>>& ladders() {
  static const std::vector<std::pair<std::string, LadderFn>> all = {
      {"dt", dt_ladder},
      {"stiffness", stiffness_ladder},
      {"tangential", tangential_ladder},
      {"cells", cells_ladder},
      {"gas_every", gas_every_ladder},
      {"protocol", protocol_ladder},
      {"drag", drag_ladder},
      {"skin", skin_ladder},
      {"presets", presets_ladder},
      {"contact", contact_ladder},
      {"gas_cells_x", gas_cells_x_ladder}};
  return all;
}

}  // namespace

sim::Case reference_case(const sim::Case& bed) {
  sim::Case c = bed;
  c.time.fidelity = sim::Fidelity::resolved;
  c.time.dt = 0;
  c.time.gas_every = 1;
  c.gas.model = sim::GasModel::coupled;
  c.inlet.schedule.clear();
  c.particles.from.clear();
  sim::derive(c);
  return c;
}

const std::vector<std::string>& knob_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& [name, fn] : ladders()) v.push_back(name);
    return v;
  }();
  return names;
}

std::vector<Rung> ladder(const std::string& knob, const sim::Case& bed, bool quick) {
  const UmfSweep sweep = quick ? quick_sweep() : UmfSweep::of(bed.experiment);
  for (const auto& [name, fn] : ladders()) {
    if (name != knob) continue;
    std::vector<Rung> rungs = fn(bed, quick);
    for (Rung& r : rungs)
      if (!r.sweep_only) r.sweep = sweep;
    return rungs;
  }
  std::string known;
  for (const std::string& n : knob_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown knob '" + knob + "'; the knobs are: " + known);
}

sim::Case rung_case(const sim::Case& bed, const Rung& rung) {
  sim::Case c = reference_case(bed);
  rung.apply(c);
  sim::derive(c);
  return c;
}

}  // namespace app::precision
