// Case: the validated, read-only description of one simulation (a TOML case file).
// Plain structs in SI units; every default sits on its field. load_case() checks everything once.
#pragma once

#include "sim/fidelity.h"
#include "sim/output_choices.h"
#include "sim/parameters.h"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sim {

inline constexpr double kGravity = 9.81;                             // g0, m/s^2
inline constexpr double kMaxInletVelocity = kInletVelocityRange.hi;  // m/s, the largest inlet U

// --- Sections of a case file ---

struct ColumnConfig {
  double width = 0.15;     // W, m, along Y (Y = 0 is the upper wall when tilted)
  double depth = 0.02;     // D, m, along X (the thin direction)
  double height = 1.0;     // H, m, along Z (Z = 0 is the gas distributor)
  double angle_deg = 0.0;  // theta, degrees from vertical, 0..90
};

enum class TracerLayout { lower_upper, left_right, none };

struct ParticlesConfig {
  int count = 20000;         // N, -
  double diameter = 4.0e-3;  // d_p, m
  double density = 2700.0;   // rho_p, kg/m^3
  std::uint64_t seed = 1;    // random seed of the pouring, -
  // Tracer groups assigned after settling: lower/upper half of the bed (group 0/1),
  // upper-wall/lower-wall half (left_right), or all 0.
  TracerLayout tracer = TracerLayout::lower_upper;
  // A bed from a file instead of the pour: a checkpoint (.fbck) or a particle CSV (the columns of
  // particles_*.csv); relative to the case file's folder. "" = pour.
  std::string from;
};

enum class TangentialDamping { mindlin, normal };
// linear: spring-dashpot on contact.stiffness (the paper's); hertz: Hertz-Mindlin on
// contact.youngs_modulus and contact.poisson (docs/model.md section 2.7).
enum class ContactModel { linear, hertz };

struct ContactConfig {
  ContactModel model = ContactModel::linear;
  double stiffness = 800.0;  // k_n, N/m (linear spring)
  // Hertz-Mindlin (model = hertz): E of the particles (0: not given; hertz needs it), and of the
  // walls with their nu (< 0: the particles' values).
  double youngs_modulus = 0;        // E, Pa
  double wall_youngs_modulus = -1;  // E_w, Pa
  double wall_poisson = -1;         // nu_w, -
  // The head-on impact speed at which a Hertz contact's duration t_c (and so a fidelity preset's
  // dt = t_c / N) and its peak stiffness (the stability limits) are taken; faster impacts are
  // shorter (t_c ~ v^-1/5).
  double reference_speed = 1.0;  // m/s
  double restitution = 0.9;      // e, particle-particle, -
  double friction = 0.3;         // mu_f, particle-particle, -
  double poisson = 0.3;          // nu, sets k_t = 2(1-nu)/(2-nu) k_n (Mindlin), -
  // k_t / k_n when > 0, in place of Mindlin's ratio from poisson (2/7 matches the tangential
  // period of a sphere's contact to the normal one); 0 = Mindlin.
  double tangential_ratio = 0;
  double wall_restitution = -1;  // e for particle-wall; < 0 means "same as restitution"
  double wall_friction = -1;     // mu_f for particle-wall; < 0 means "same as friction"
  // mu_f on the front and back walls (X = 0 and X = D, the thin direction); < 0: wall_friction.
  double front_back_friction = -1;
  // mu_r, rolling resistance of every contact (particle and wall): a torque mu_r R* k_n delta
  // against the relative rolling (sim/particles/contact_law.h); 0: none.
  double rolling_friction = 0;
  // eta_t = 2 zeta sqrt(m* k_t) (mindlin) or eta_t = eta_n (normal, as some Tsuji codes did).
  TangentialDamping tangential_damping = TangentialDamping::mindlin;
  bool clamp_normal = false;  // forbid attractive normal force at the end of a contact
};

// k_t: contact.tangential_ratio x k_n when given, else Mindlin's 2(1-nu)/(2-nu) k_n.
double tangential_stiffness(const ContactConfig& contact);

// Hertz-Mindlin's constants from the contact keys (contact.youngs_modulus, poisson, the walls' E
// and nu, restitution, clamp_normal, tangential_ratio; "same as" markers < 0 read as the
// particles' values), particle-particle and particle-wall: E*, k_t / S_n (4 G*/E*, or
// contact.tangential_ratio) and the dashpot coefficient g_n (docs/model.md section 2.7). The
// contact law and the derived numbers both take them from here (sim/case/contact_numbers.cpp).
struct HertzConstants {
  double e_star_pp = 0, e_star_pw = 0;  // Pa
  double r_t_pp = 0, r_t_pw = 0;        // -
  double g_n_pp = 0, g_n_pw = 0;        // -
};
HertzConstants hertz_constants(const ContactConfig& contact);

enum class GasModel { none, coupled };
// seed: Ergun (eps <= 0.8) / Wen-Yu (eps^-2.7, C_D 0.43 above Re 1000), the paper's constants;
// gidaspow: the standard Gidaspow constants (eps^-2.65, C_D 0.44); gidaspow_smooth: Gidaspow with a
// smooth blend across eps = 0.8 (case-file string "gidaspow-smooth").
enum class DragModel { seed, gidaspow, gidaspow_smooth };

struct GasConfig {
  GasModel model = GasModel::none;  // none: DEM only; coupled: the locally averaged gas (section 3)
  double density = 1.205;           // rho_g, kg/m^3 (air, ambient)
  double viscosity = 1.8e-5;        // mu, Pa s
  int cells_x = 1;    // nx, cells through the depth D: 1 is the depth-averaged gas, > 1 the 3-D gas
  int cells_y = 15;   // ny, cells across the width W (gas.cells = [ny, nz] or [nx, ny, nz])
  int cells_z = 100;  // nz, cells along the height H
  double cell_size = 0.0;  // m; > 0 sets ny = round(W/size), nz = round(H/size)
  DragModel drag = DragModel::seed;
  double eps_floor = 0.3;  // lowest void fraction the solver sees (counted when it acts), -
};

struct InletPoint {
  double t = 0;  // s since the gas was switched on (the start of the run, after settling)
  double u = 0;  // superficial velocity, m/s
};

// An orifice in the distributor (inlet.jets): over y in [center - width/2, center + width/2] the
// gas enters at U + velocity (superficial), from `start` s after the gas went on, for `duration`
// s (0: stays open).
struct InletJet {
  double center = 0;    // m, Y of its middle
  double width = 0;     // m, along Y (at least one gas cell)
  double velocity = 0;  // m/s, superficial, added to U over the width
  double start = 0;     // s after gas-on
  double duration = 0;  // s open; 0 = from start on
  double x_center = 0;  // m, X of its middle (the 3-D gas)
  double x_width = 0;   // m, along X (at least one gas cell); 0 = the whole depth
};

struct InletConfig {
  double velocity = 0.0;  // U, superficial gas velocity, m/s (when no schedule is given)
  // Piecewise-linear U(t): [[t, U], ...], t non-decreasing; two points at one t make a step. Before
  // the first point U is the first U, after the last the last U. Empty: constant `velocity`.
  std::vector<InletPoint> schedule;
  std::vector<InletJet> jets;  // orifices on top of U (none: a uniform distributor)
};

// U(t) of a piecewise-linear schedule (not empty), and of the inlet (its schedule if any, else
// its constant velocity).
double scheduled_velocity(const std::vector<InletPoint>& schedule, double t);
double inlet_velocity(const InletConfig& inlet, double t);

// The most velocity the jets add to U anywhere over the distributor (jets that overlap add up,
// whenever each is open), m/s; 0 without jets.
double peak_jet_velocity(const std::vector<InletJet>& jets);

struct TimeConfig {
  Fidelity fidelity = Fidelity::paper;
  double dt = 0.0;    // s; 0 = chosen by fidelity; a value > 0 selects fidelity "custom"
  double end = 0.5;   // s of simulated time after the bed has settled
  int gas_every = 0;  // DEM steps per gas step; 0 = chosen by fidelity (1 for paper and custom)
};

struct FillConfig {
  // Random sequential (non-overlapping) insertion into the column, then settling under gravity.
  double packing_fraction = 0.25;  // solid fraction of the poured cloud, - (0.05..0.35)
  double max_time = 3.0;           // s, give up settling after this simulated time
  double rest_velocity = 0.01;     // m/s, settled when the rms particle speed falls below this
  double max_velocity = 0.25;      // m/s, ... and no particle moves faster than this (rattlers)
  bool settle = true;              // settle the poured (or read) bed before the run
  // mu_f of every contact (particle and wall) while pouring and settling; < 0: the run's own.
  double friction = -1;
};

struct NumericsConfig {
  double skin = 0.5;  // neighbour-list skin as a fraction of the largest diameter, -
  int threads = 0;    // OpenMP threads; 0 = all available
};

struct OutputConfig {
  double every = 0.01;     // s of simulated time between diagnostics rows and snapshots
  double frame_every = 0;  // s between rendered frames (PNG); 0 = no frames
  double vtk_every = 0;    // s between ParaView files (.vtu/.vtp, .vti, .pvd); 0 = none
  int width = 1280;        // pixels, 16..7680 (case key output.resolution = [width, height])
  int height = 720;        // pixels, 16..7680
  ColourMode colour_by = ColourMode::group;  // "group" | "speed" | "vertical_velocity"
  ViewMode view = ViewMode::lab;             // "lab" (column tilted) | "column" (upright)
  bool voidage_map = true;                   // draw the gas void-fraction map beside the particles
  // m of the column drawn above the distributor in frames and the UI (the empty freeboard above
  // is left out, so the bed fills the picture); 0 = the whole column.
  double view_height = 0;
  // Void fraction of the bubble outlines and of the bubbles a coupled run tracks (bubbles.csv,
  // sim/analysis/bubbles.h), in (0, 1); 0 = no outlines, no tracking.
  double bubble_eps = 0.8;
  // The 3-D gas seen in the void maps, the bubble tracker and the gas files: the cells at this X
  // (m, a slice through the depth), or their depth average when < 0.
  double slice_x = -1;
  bool movie = true;   // assemble the frames into movie.mp4 with ffmpeg when installed
  int movie_fps = 25;  // frames per second of the movie, 1..120
  // s of simulated time between checkpoints (DIR/checkpoint/state_NNNNNN.fbck, the last two
  // kept); 0 = only the last state, at the end or when the run is interrupted.
  double checkpoint_every = 0;
  RenderBackend backend = RenderBackend::osmesa;          // "osmesa" | "egl"
  VtkCompression vtk_compression = VtkCompression::zlib;  // "zlib" | "lz4" | "none"
  ParticleFormat particle_format = ParticleFormat::vtu;   // "vtu" | "vtp"
};

// The paper's experiments on this bed (`fluidbed experiment ...`, `fluidbed reproduce`).
// Plain values; app/experiments maps them onto its runs. Command-line options override them.
struct ExperimentConfig {
  std::vector<double> angles = {0, 10, 20, 30};  // degrees, each 0..90
  // The runs at the bubbling velocity (bubbles, profiles, fractional fluidization, mixing).
  double velocity = 4.0;       // m/s
  double warmup = 0.5;         // s after the gas goes on, not time-averaged
  double duration = 2.5;       // s time-averaged after that
  double sample_every = 0.02;  // s between analysed snapshots
  int seeds = 3;               // pourings per angle for mixing (particles.seed, seed + 1, ...)
  // The u_mf sweep (defluidization): fluidize, then hold each level from high to low.
  double fluidize_velocity = 4.5;  // m/s
  double fluidize_time = 1.0;      // s
  // Every experiment's gas comes on as a linear ramp from 0 to its velocity over this time (the
  // u_mf sweep's before its fluidizing hold, a bubbling run's inside its warm-up); 0: a step.
  double gas_ramp = 0;  // s
  std::vector<double> umf_levels = {4.5,  4.0, 3.5,  3.0, 2.75, 2.5, 2.25, 2.0,
                                    1.75, 1.5, 1.25, 1.0, 0.75, 0.5, 0.25};  // m/s
  double umf_hold = 0.6;                                                     // s each level is held
  double umf_skip = 0.2;  // s of it discarded (the transient after the step)
  int umf_seeds = 1;      // pourings per angle for the u_mf sweep (particles.seed, seed + 1, ...)
  // `fluidbed precision`: the case whose bed runs every knob's ladder but the presets' (tilted
  // to this case's angle); "" = this bed. An absolute path once loaded.
  std::string ladder_bed;
};

// The case-file spelling of each choice ("vertical_velocity", "egl", ...).
std::string_view name_of(ColourMode mode);
std::string_view name_of(ViewMode mode);
std::string_view name_of(RenderBackend backend);
std::string_view name_of(VtkCompression compression);
std::string_view name_of(ParticleFormat format);

// The largest overlap, in particle diameters, `check` accepts for a bed pressed against the lid
// (Derived::lid_overlap). Measured on cases/demo (3000 particles, 0.6 m column, 30 deg) at the
// paper's dt, 2.5 s from gas-on: estimates up to 0.20 d (U 6.5 m/s) ran, measured overlap 0.37 d;
// from 0.24 d (7.0 m/s) every run blew up at the run's 0.5 d limit (docs/model.md section 2.6,
// docs/precision/stability_demo/stability.md).
inline constexpr double kLidOverlapLimit = 0.2;
// An overlap above this many particle diameters ends a run as a blow-up (sim/step.cpp).
inline constexpr double kBlowUpOverlap = 0.5;

struct Derived;
struct Case;
// Whether a plug the gas lifts (at up to inlet_velocity_max) can strike the lid faster than
// impact_velocity: `check` warns of it, and the stability map counts the failure as named.
bool plug_can_strike_lid(const Derived& d);

// The largest uniform inlet velocity (m/s) at which the case's dt stays within its stability limit,
// where that limit falls with U (Hertz-Mindlin: the stiffest impact and the lid load grow with it,
// docs/model.md section 2.7); 0 where it does not (the linear law, no coupled gas, a dt stable up
// to the largest inlet velocity, or one unstable at rest). The UI's U slider stops there.
double stable_inlet_velocity(const Case& setup);

// Derived numbers of the contact law and time step (docs/model.md section 2), filled by derive().
struct Derived {
  double particle_volume = 0;         // m^3
  double particle_mass = 0;           // kg
  double moment_of_inertia = 0;       // kg m^2
  double reduced_mass_pp = 0;         // m* for two equal particles, kg
  double zeta_pp = 0, zeta_pw = 0;    // damping ratios, -
  double eta_n_pp = 0, eta_n_pw = 0;  // normal dashpots, N s/m
  // Normal and tangential stiffness, N/m: contact.stiffness and k_t (linear), or (hertz) the
  // tangent stiffness 2 E* sqrt(R* delta_max) of a p-p impact at contact.reference_speed at its
  // peak overlap, the stiffest moment of the contact, and r_t times it: the packed bed's limit
  // and the rotational mode use them (one pair's limit takes an impact at stability_speed).
  double k_n = 0;
  double k_t = 0;
  // Hertz-Mindlin (docs/model.md section 2.7; 0 for the linear law):
  double hertz_e_star_pp = 0, hertz_e_star_pw = 0;  // E*, Pa
  // The impact speed one pair's stability limit takes: max(contact.reference_speed, U_max).
  double stability_speed = 0;  // m/s
  double peak_overlap_pp = 0;  // delta_max of a p-p impact at contact.reference_speed, m
  // S_n of a p-p contact under the force with which the gas presses the bed on the lid (0: none).
  double pressed_stiffness = 0;     // N/m
  double rayleigh_time = 0;         // T_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766), s
  double contact_time_pp = 0;       // t_c particle-particle, s
  double contact_time_pw = 0;       // t_c particle-wall, s
  double tsuji_dt = 0;              // T/10 = 2 pi sqrt(m/k_n)/10, s
  double dt = 0;                    // the time step in use, s
  int gas_every = 1;                // DEM steps per gas step in use (time.gas_every or preset)
  double stability_limit = 0;       // largest stable dt: packed bed (6 contacts) and pair, s
  double stability_limit_pair = 0;  // ... of one isolated pair or particle-wall contact, s
  double steps_per_contact = 0;     // t_c / dt, -
  // The rotational mode of a particle held by kPackedNeighbours tangential springs:
  // omega_rot^2 = Z k_t r^2 / I = 2.5 Z k_t / m. Velocity Verlet loses it above omega_rot dt = 2.
  double rotational_omega_dt = 0;  // omega_rot dt, -
  double rotational_limit = 0;     // largest dt that keeps it, s
  // Gas convection: CFL = (U_max / gas.eps_floor) dt gas_every / min(dy, dz), U_max the largest
  // inlet velocity of the case (inlet.velocity or the schedule's largest), U / eps_floor the
  // fastest interstitial gas (measured on the default bed at 30 degrees: 14.5 m/s in the
  // upper-wall channel at U = 4 m/s, against 4 / 0.3 = 13.3).
  double gas_cfl = 0;              // -
  double gas_cfl_velocity = 0;     // U_max, m/s
  double inlet_velocity_max = 0;   // ... without the jets (the velocity across the whole bed), m/s
  double gas_velocity_limit = 0;   // the largest U at CFL 1 (the UI's and runner's cap), m/s
  double expected_bed_height = 0;  // m, at solid fraction 0.60
  double bed_weight_per_area = 0;  // N/m^2: the fluidized plateau pressure drop at this angle
  // A bed the gas holds against the lid (docs/model.md section 2.6): Ergun's pressure drop at the
  // largest inlet velocity through the settled bed (solid fraction 0.60), less the bed's weight,
  // presses its top layer (6 phi / (pi d^2) particles per m^2) on the lid, each on a spring k_n.
  // Their overlap, in d (0 without the coupled gas), and the U at which it reaches
  // kLidOverlapLimit (0: the gas is off).
  double lid_overlap = 0;         // -
  double lid_velocity_limit = 0;  // m/s
  // The speed at which a particle striking a wall head-on overlaps it by kBlowUpOverlap (the
  // undamped spring: v sqrt(m / k_n) = 0.5 d). A plug the gas lifts rises at up to U and can
  // strike the lid so (`check` warns above it).
  double impact_velocity = 0;  // m/s
  // Gas (filled whatever gas.model is, for `fluidbed check`):
  double gas_cell_x = 0;                  // dx = D/nx (the 3-D gas; D for the depth-averaged), m
  double gas_cell_y = 0, gas_cell_z = 0;  // dy = W/ny, dz = H/nz, m
  double gas_cell_min = 0;                // the smallest of them (dx only for the 3-D gas), m
  double umf_ergun = 0;                   // u_mf from Ergun with g, eps_mf = 0.45, m/s
  double umf_ergun_tilted = 0;            // ... with g cos(theta), m/s
  double umf_wen_yu = 0;                  // Wen-Yu correlation (C1 = 33.7, C2 = 0.0408), m/s
  double terminal_velocity = 0;           // single particle in still air, C_D per gas.drag, m/s
};

struct Case {
  ColumnConfig column;
  ParticlesConfig particles;
  ContactConfig contact;
  GasConfig gas;
  InletConfig inlet;
  TimeConfig time;
  FillConfig fill;
  NumericsConfig numerics;
  OutputConfig output;
  ExperimentConfig experiment;
  Derived derived;     // filled by derive(); never read from the file
  std::string source;  // path (or "<string>") the case came from
  // Settings that run but cost accuracy, each with its measured consequence and the fix
  // (filled by load_case; `fluidbed check` and `fluidbed run` print them).
  std::vector<std::string> warnings;
};

// All problems found in one pass; what() lists one per line as "key.path: message (got value)".
class CaseError : public std::runtime_error {
 public:
  explicit CaseError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

// Parse, apply "key=value" overrides (TOML values; a bare word is a string), validate, derive.
// Throws CaseError with every problem found.
Case load_case(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});
Case load_case_string(const std::string& toml_text, const std::vector<std::string>& overrides = {});

// Fill case.derived from the other fields (called by load_case; tests that build a Case by hand
// call it).
void derive(Case& setup);

// The resolved case as TOML text (every key, defaults included), loadable by load_case_string.
std::string to_toml(const Case& setup);

// Human-readable report of the derived numbers (for `fluidbed check`).
std::string describe_derived(const Case& setup);

}  // namespace sim
