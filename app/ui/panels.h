// The ImGui panels of `fluidbed ui`: run control, physics, view, live plots and the status line.
// GL-free: draw_panels() only builds ImGui widgets and returns what the user asked for (runner
// commands, a new view), so it is tested with synthetic input and no renderer.
#pragma once

#include "sim/case.h"

#include "render/scene.h"

#include "app/ui/layout.h"
#include "app/ui/runner.h"

#include <deque>
#include <string>
#include <vector>

namespace app {

// A bed the physics panel can reset to (particle count and size); the rest from the case.
struct BedPreset {
  std::string name;
  std::int64_t count;
  double diameter;  // m
};
const std::vector<BedPreset>& bed_presets();

// Rolling history for the live plots (the last `window` seconds of simulated time).
struct LivePlots {
  double window = 2.0;  // s
  std::deque<float> time, pressure_drop, bed_height, mixing, dm;
  void add(double t, double dp, double height, double lacey, double degree_of_mixing);
  void clear();
};

// dP against U over the whole run (not a window, cleared by a reset): the mean dP of the samples
// in each bin of U, which draws the fixed-bed line, the plateau and u_mf as U is ramped.
struct DpCurve {
  double bin = 0.05;  // m/s
  std::vector<double> sum;
  std::vector<int> count;
  void add(double u, double dp);
  void clear();
  // The bins with samples: U at the bin centre (m/s) and the mean dP (Pa), ascending in U.
  void points(std::vector<float>& u, std::vector<float>& dp) const;
};

// What the UI shows and edits; the UI thread owns it.
struct UiState {
  float angle_deg = 0;                // slider, over sim::kAngleRange
  float inlet_velocity = 0;           // slider, 0 to max_inlet_velocity
  bool inlet_follows_runner = false;  // a U(t) ramp runs: the slider shows the simulation's U
  // The slider's top: 6 m/s, or lower where the gas convection's CFL limit of the case's dt,
  // gas_every and cells is lower (above it the explicit convection diverges), m/s.
  float max_inlet_velocity = 6;
  double umf = 0;            // marked on the U slider (Ergun with the case's eps_mf), m/s
  bool gas = true;           // the case has a gas
  int preset = -1;           // index into bed_presets(); -1: the case's bed
  render::ViewOptions view;  // colour, map, outlines, 3-D, camera
  // A 3-D gas's slices through the depth (run_case's gas.cells_x; 0: a depth-averaged gas) and
  // the one the void map shows (the runner's sim::GasState::view_slice; -1: the depth average).
  int slices = 0;
  int slice = -1;
  std::string record_dir = "recording";
  std::string snapshot_path = "snapshot";
  LivePlots plots;
  DpCurve dp_curve;
  // The bed's buoyant weight per distributor area in the upright column, Pa; the plateau's dP
  // at an angle is this times cos(angle) (bed_weight_mark()).
  double bed_weight = 0;
  // The bubble tracker's view of the newest snapshot (sim::detect_bubbles): -1 before any.
  int bubbles = -1;
  std::string regime;  // "fixed bed", "bubbling", "slugging", ... ("": not known yet)
  std::string lesson;  // the lesson's current step (the script's `say`), shown over the view
  // What the status line shows about speed and fidelity.
  double ui_fps = 0, view_fps = 0;
  std::string fidelity;  // e.g. "seed dt 2e-4 s = t_c/3.7, realised e 0.80-1.03"
  // The case the runner was started with; a bed preset replaces its particles only.
  sim::Case run_case;
  int resets_followed = 0;  // the runner's reset count the sliders last took their values from
};

// The case the UI's runner runs: `setup`, with numerics.threads = 0 (all cores) made all cores but
// one (of `hardware_threads`), which the view renderer and the UI need.
sim::Case ui_run_case(const sim::Case& setup, unsigned hardware_threads);

// The UI's state at start: the sliders at the case's angle and first U, run_case from
// ui_run_case().
UiState initial_ui_state(const sim::Case& setup, unsigned hardware_threads);

// The case a bed-preset reset builds: `running` with the preset's particle count and diameter (and
// its derived numbers made again for them).
sim::Case preset_case(const sim::Case& running, const BedPreset& preset);

// Once the runner has built the bed of a reset it had not shown before (status.resets changed and
// the bed runs or is paused), the sliders take the runner's angle, U and slice. Called by
// draw_panels().
void follow_runner(UiState& state, const RunnerStatus& status);

// The slice of cells through the depth that holds x (m; sim::slice_through), -1 for x < 0 or a
// depth-averaged gas.
int slice_at(const UiState& state, double x);

// The command that shows slice `slice` of the 3-D gas (its centre, m through the depth), or the
// depth average for slice < 0.
Command view_slice_command(const UiState& state, int slice);

// Where a widget was drawn (screen pixels): for scripted input and tests. `width` is the frame
// of a slider without its label.
struct WidgetRect {
  float x = 0, y = 0, width = 0, height = 0;
};

struct PanelResult {
  std::vector<Command> commands;  // for the runner, in order
  bool view_changed = false;      // state.view differs from before: re-render
  bool quit = false;
  WidgetRect pause, reset, angle, inlet_velocity, bed;  // hit targets of this frame
  WidgetRect slice_mean, slice;       // a 3-D gas's "depth average" box and slice slider (0: none)
  std::vector<WidgetRect> bed_items;  // the presets in the open "bed" list (empty: closed)
};

// Builds the panels in the current ImGui frame (between NewFrame and Render) at the right of a
// display, sized by `layout` (assets/ui/layout.toml). Reads the runner's status (follow_runner()
// first); edits `state`.
PanelResult draw_panels(UiState& state, const RunnerStatus& status, const UiLayout& layout);

// The dP a fluidized bed carries at the slider's angle now: the upright weight per area times
// cos(angle), Pa (the "bed weight / area" mark of the dP-U plot).
double bed_weight_mark(const UiState& state);

// Where u_mf sits along the U slider, 0..1 of its frame (the slider runs from 0 to
// state.max_inlet_velocity).
double umf_tick_fraction(const UiState& state);

// The upright bed's buoyant weight per distributor area of a case, Pa.
double upright_bed_weight(const sim::Case& setup);

// The U slider's top for a case: 6 m/s, or the gas CFL limit where that is lower.
float max_inlet_velocity(const sim::Case& setup);

// A fidelity line for the status bar: dt, steps per contact, the realised restitution band.
std::string fidelity_line(const sim::Case& setup);

}  // namespace app
