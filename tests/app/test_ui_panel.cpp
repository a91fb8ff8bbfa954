// The ImGui panels without a renderer: synthetic mouse input drags the sliders and presses the
// buttons, and the commands the panels emit are checked; after a reset the sliders follow the
// runner; a bed preset starts from the case the runner runs.
#include "sim/parameters.h"

#include "app/ui/charts.h"
#include "app/ui/panels.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

namespace {

class PanelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(1280, 800);
    io.DeltaTime = 1.0f / 60;
    io.IniFilename = nullptr;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // the atlas is built; never uploaded
    setup_.gas.model = sim::GasModel::coupled;
    setup_.numerics.threads = 0;  // all cores: the UI's runner keeps one free
    sim::derive(setup_);
    state_ = app::initial_ui_state(setup_, 4);
    status_.phase = app::Phase::running;
    status_.angle_deg = state_.angle_deg;
    status_.inlet_velocity = state_.inlet_velocity;
  }
  void TearDown() override { ImGui::DestroyContext(); }

  // One frame with the mouse at (x, y), button down or up.
  app::PanelResult frame(float x, float y, bool down) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(x, y);
    io.MouseDown[0] = down;
    ImGui::NewFrame();
    app::PanelResult r = app::draw_panels(state_, status_, app::load_ui_layout());
    ImGui::Render();
    for (const auto& c : r.commands) emitted_.push_back(c);
    return r;
  }
  app::PanelResult idle() { return frame(-100, -100, false); }
  // Hover, press, release in the middle of a widget (a click fires on release).
  void click(const app::WidgetRect& r) {
    const float x = r.x + r.width / 2, y = r.y + r.height / 2;
    frame(x, y, false);
    frame(x, y, true);
    frame(x, y, false);
  }
  // Presses a slider at `fraction` of its width and lets go.
  void set_slider(const app::WidgetRect& r, float fraction) {
    const float x = r.x + fraction * r.width, y = r.y + r.height / 2;
    frame(x, y, false);
    frame(x, y, true);
    frame(x, y, false);
  }
  // The runner has applied what the panel sent: its status shows the sliders' values.
  void runner_takes_the_sliders() {
    status_.angle_deg = state_.angle_deg;
    status_.inlet_velocity = state_.inlet_velocity;
  }
  // The runner has built the bed of a reset: the case's controls, another reset counted.
  void runner_has_reset(app::Phase phase, double angle, double u) {
    ++status_.resets;
    status_.phase = phase;
    status_.angle_deg = angle;
    status_.inlet_velocity = u;
  }

  sim::Case setup_;
  app::UiState state_;
  app::RunnerStatus status_;
  std::vector<app::Command> emitted_;
};

TEST_F(PanelTest, NothingHappensWithoutInput) {
  for (int k = 0; k < 3; ++k) idle();
  EXPECT_TRUE(emitted_.empty());
}

TEST_F(PanelTest, DraggingTheAngleSliderSetsTheAngle) {
  idle();
  const app::WidgetRect r = idle().angle;
  ASSERT_GT(r.width, 50);
  const float y = r.y + r.height / 2;
  frame(r.x + 2, y, false);  // hover the left end
  frame(r.x + 2, y, true);   // press: the value jumps to the left end (0 deg)
  for (float f = 0.1f; f <= 0.751f; f += 0.05f) frame(r.x + f * r.width, y, true);
  frame(r.x + 0.75f * r.width, y, false);  // release
  ASSERT_FALSE(emitted_.empty());
  for (const auto& c : emitted_) EXPECT_EQ(c.kind, app::Command::Kind::set_angle);
  // 75% along the slider over the case's angle range (0-90 deg) is 67.5 deg, less half a grab's
  // width either way.
  EXPECT_NEAR(emitted_.back().value, 0.75 * sim::kAngleRange.hi, 0.05 * sim::kAngleRange.hi);
  EXPECT_NEAR(state_.angle_deg, emitted_.back().value, 1e-9);
  // The values increase as the mouse moves right.
  for (std::size_t k = 1; k < emitted_.size(); ++k)
    EXPECT_GE(emitted_[k].value, emitted_[k - 1].value);
}

TEST_F(PanelTest, TheWeightMarkFollowsTheTilt) {
  // A bed made at 30 degrees, then tilted upright with the slider: the "bed weight / area" mark
  // of the dP-U plot is the weight per area times cos(angle) at the slider's angle, not at the
  // case's. Upright it is the whole weight (the 30-degree value / cos 30); tilted to 60 degrees
  // half of it.
  sim::Case tilted = setup_;
  tilted.column.angle_deg = 30;
  sim::derive(tilted);
  state_ = app::initial_ui_state(tilted, 4);
  const double at_30 = tilted.derived.bed_weight_per_area;
  EXPECT_NEAR(app::bed_weight_mark(state_), at_30, 1e-9 * at_30);
  idle();
  set_slider(idle().angle, 0.0f);  // the slider's left end: 0 degrees
  ASSERT_NEAR(state_.angle_deg, 0.0, 1e-6);
  const double upright = at_30 / std::cos(std::numbers::pi / 6);
  EXPECT_NEAR(app::bed_weight_mark(state_), upright, 1e-6 * upright);
  state_.angle_deg = 60;
  EXPECT_NEAR(app::bed_weight_mark(state_), 0.5 * upright, 1e-6 * upright);
}

TEST_F(PanelTest, TheUmfTickSitsAtUmfOverTheSlidersTop) {
  // The U slider runs from 0 to max_inlet_velocity: u_mf 2 m/s on a 4 m/s slider is half way,
  // on a 6 m/s one a third; above the top it stays at the end.
  state_.umf = 2.0;
  state_.max_inlet_velocity = 4.0f;
  EXPECT_NEAR(app::umf_tick_fraction(state_), 0.5, 1e-12);
  state_.max_inlet_velocity = 6.0f;
  EXPECT_NEAR(app::umf_tick_fraction(state_), 1.0 / 3.0, 1e-7);
  state_.umf = 7.0;
  EXPECT_EQ(app::umf_tick_fraction(state_), 1.0);
}

TEST_F(PanelTest, DraggingTheGasSliderSetsTheInletVelocity) {
  idle();
  const app::WidgetRect r = idle().inlet_velocity;
  ASSERT_GT(r.width, 50);
  const float y = r.y + r.height / 2;
  frame(r.x + 0.5f * r.width, y, false);
  frame(r.x + 0.5f * r.width, y, true);
  frame(r.x + 0.5f * r.width, y, false);
  ASSERT_FALSE(emitted_.empty());
  EXPECT_EQ(emitted_.back().kind, app::Command::Kind::set_inlet_velocity);
  EXPECT_NEAR(emitted_.back().value, 3.0, 0.5);  // the middle of 0-6 m/s
}

TEST_F(PanelTest, PressingPauseThenResume) {
  idle();
  app::WidgetRect r = idle().pause;
  frame(r.x + r.width / 2, r.y + r.height / 2, false);
  frame(r.x + r.width / 2, r.y + r.height / 2, true);
  frame(r.x + r.width / 2, r.y + r.height / 2, false);  // a click fires on release
  ASSERT_EQ(emitted_.size(), 1u);
  EXPECT_EQ(emitted_[0].kind, app::Command::Kind::pause);
  status_.phase = app::Phase::paused;  // the runner took it: the button now says Resume
  r = idle().pause;
  frame(r.x + r.width / 2, r.y + r.height / 2, false);
  frame(r.x + r.width / 2, r.y + r.height / 2, true);
  frame(r.x + r.width / 2, r.y + r.height / 2, false);
  ASSERT_EQ(emitted_.size(), 2u);
  EXPECT_EQ(emitted_[1].kind, app::Command::Kind::resume);
}

TEST_F(PanelTest, AfterAResetTheSlidersShowTheRunnersValues) {
  state_.angle_deg = 20;
  state_.inlet_velocity = 1;
  runner_takes_the_sliders();
  idle();
  const app::PanelResult r = idle();
  set_slider(r.angle, 0.75f);          // ~67 deg (of the 0-90 range)
  set_slider(r.inlet_velocity, 0.5f);  // ~3 m/s
  ASSERT_GT(state_.angle_deg, 40);
  ASSERT_GT(state_.inlet_velocity, 2.5);
  runner_takes_the_sliders();
  idle();
  emitted_.clear();
  click(idle().reset);
  ASSERT_EQ(emitted_.size(), 1u);
  EXPECT_EQ(emitted_[0].kind, app::Command::Kind::reset);
  EXPECT_FALSE(emitted_[0].reset_case.has_value());

  // The bed is being made: the runner's status still shows the old bed's controls.
  ++status_.resets;
  status_.phase = app::Phase::settling;
  idle();
  EXPECT_GT(state_.angle_deg, 40);
  // The new bed runs at the case's controls: the sliders show them.
  --status_.resets;
  runner_has_reset(app::Phase::running, 20, 1);
  idle();
  EXPECT_FLOAT_EQ(state_.angle_deg, 20);
  EXPECT_FLOAT_EQ(state_.inlet_velocity, 1);
  EXPECT_EQ(emitted_.size(), 1u);  // following the runner sends nothing

  // The user's next move stands while the runner's status lags behind it.
  const double half = 0.5 * sim::kAngleRange.hi;
  set_slider(idle().angle, 0.5f);
  EXPECT_NEAR(state_.angle_deg, half, 3);
  idle();
  EXPECT_NEAR(state_.angle_deg, half, 3);
}

TEST_F(PanelTest, AThreeDGasShowsTheSliceChosenInTheViewPanel) {
  // A depth-averaged gas has no slice control.
  idle();
  EXPECT_EQ(idle().slice_mean.width, 0);
  // 4 cells through a 20 mm depth, shown as their depth average (output.slice_x < 0).
  setup_.gas.cells_x = 4;
  sim::derive(setup_);
  state_ = app::initial_ui_state(setup_, 4);
  ASSERT_EQ(state_.slices, 4);
  ASSERT_EQ(state_.slice, -1);
  idle();
  app::PanelResult r = idle();
  ASSERT_GT(r.slice_mean.width, 0);
  EXPECT_EQ(r.slice.width, 0);  // no slider while the average is shown
  click(r.slice_mean);          // off: the middle slice, x 10-15 mm, centre 12.5 mm
  ASSERT_EQ(emitted_.size(), 1u);
  EXPECT_EQ(emitted_[0].kind, app::Command::Kind::set_view_slice);
  EXPECT_DOUBLE_EQ(emitted_[0].value, 0.0125);
  EXPECT_EQ(state_.slice, 2);
  idle();
  r = idle();
  ASSERT_GT(r.slice.width, 50);
  set_slider(r.slice, 0.02f);  // the left end: slice 1, x 0-5 mm
  ASSERT_EQ(emitted_.size(), 2u);
  EXPECT_DOUBLE_EQ(emitted_[1].value, 0.0025);
  EXPECT_EQ(state_.slice, 0);
  idle();
  click(idle().slice_mean);  // on again: the depth average
  ASSERT_EQ(emitted_.size(), 3u);
  EXPECT_LT(emitted_[2].value, 0);
  EXPECT_EQ(state_.slice, -1);
  // A reset's bed shows the case's view again (the runner's status says which).
  status_.view_slice = 3;
  runner_has_reset(app::Phase::running, 0, 1);
  idle();
  EXPECT_EQ(state_.slice, 3);
  EXPECT_EQ(emitted_.size(), 3u);
  // The case's output.slice_x picks the slice at start, as the simulation does.
  setup_.output.slice_x = 0.0151;
  EXPECT_EQ(app::initial_ui_state(setup_, 4).slice, 3);
}

TEST_F(PanelTest, ABedPresetStartsFromTheRunningCaseAndTheSlidersFollowIt) {
  idle();
  click(idle().bed);
  idle();  // the list is sized in its first frame
  const app::PanelResult open = idle();
  const std::size_t k = 3;  // 8,000 x 3 mm
  ASSERT_EQ(open.bed_items.size(), app::bed_presets().size());
  ASSERT_EQ(app::bed_presets()[k].diameter, 3e-3);
  ASSERT_NE(setup_.particles.diameter, 3e-3);
  state_.angle_deg = 33;  // the user's, before the reset
  runner_takes_the_sliders();
  click(open.bed_items[k]);
  ASSERT_EQ(emitted_.size(), 1u);
  ASSERT_EQ(emitted_[0].kind, app::Command::Kind::reset);
  ASSERT_TRUE(emitted_[0].reset_case.has_value());
  const sim::Case& next = *emitted_[0].reset_case;
  EXPECT_EQ(next.particles.count, 8000);
  EXPECT_EQ(next.particles.diameter, 3e-3);
  EXPECT_EQ(next.numerics.threads, 3);  // the runner's, not the set-up case's 0
  EXPECT_EQ(next.gas.model, sim::GasModel::coupled);
  // The derived numbers are those of the 3 mm particles.
  sim::Case expected = setup_;
  expected.particles.count = 8000;
  expected.particles.diameter = 3e-3;
  sim::derive(expected);
  EXPECT_DOUBLE_EQ(next.derived.particle_mass, expected.derived.particle_mass);
  EXPECT_DOUBLE_EQ(next.derived.dt, expected.derived.dt);
  EXPECT_DOUBLE_EQ(state_.umf, expected.derived.umf_ergun);  // the U slider's mark
  EXPECT_EQ(state_.preset, static_cast<int>(k));

  runner_has_reset(app::Phase::paused, setup_.column.angle_deg, 0.7);
  idle();
  EXPECT_FLOAT_EQ(state_.angle_deg, static_cast<float>(setup_.column.angle_deg));
  EXPECT_FLOAT_EQ(state_.inlet_velocity, 0.7f);
}

TEST(UiRunCase, AllCoresButOneUnlessTheCaseSaysHowMany) {
  sim::Case c;
  c.numerics.threads = 0;
  EXPECT_EQ(app::ui_run_case(c, 4).numerics.threads, 3);
  EXPECT_EQ(app::ui_run_case(c, 1).numerics.threads, 1);
  EXPECT_EQ(app::ui_run_case(c, 0).numerics.threads, 1);  // unknown core count
  c.numerics.threads = 2;
  EXPECT_EQ(app::ui_run_case(c, 8).numerics.threads, 2);
}

TEST(FidelityLine, NamesStepsPerContactAndRestitution) {
  sim::Case c;
  sim::derive(c);
  const std::string seed = app::fidelity_line(c);
  EXPECT_NE(seed.find("t_c/3.7"), std::string::npos) << seed;
  EXPECT_NE(seed.find("0.80-1.03"), std::string::npos) << seed;
  c.time.fidelity = sim::Fidelity::resolved;
  sim::derive(c);
  EXPECT_NE(app::fidelity_line(c).find("t_c/20"), std::string::npos) << app::fidelity_line(c);
  c.time.fidelity = sim::Fidelity::demo;
  sim::derive(c);
  // The U slider stops at the gas CFL limit where that is below 6 m/s: eps_floor x cell /
  // (dt gas_every) = 0.3 x 10 mm / (1.87e-4 s x 2) = 8.0 m/s for demo on the default cells, so
  // 6; on 5 mm cells 4.0 m/s.
  EXPECT_FLOAT_EQ(app::max_inlet_velocity(c), 6.0f);
  sim::Case fine = c;
  fine.gas.cells_y = 30;
  fine.gas.cells_z = 200;
  sim::derive(fine);
  EXPECT_NEAR(app::max_inlet_velocity(fine), 4.0f, 0.02f);
  // ... and at the velocity that presses a bed held on the lid by more than `check` accepts:
  // softer springs overlap more under the same load.
  sim::Case soft = c;
  soft.gas.model = sim::GasModel::coupled;
  soft.contact.stiffness = 200;
  sim::derive(soft);
  ASSERT_GT(soft.derived.lid_velocity_limit, 0);
  ASSERT_LT(soft.derived.lid_velocity_limit, 6.0);
  EXPECT_FLOAT_EQ(app::max_inlet_velocity(soft),
                  static_cast<float>(soft.derived.lid_velocity_limit));
  // ... and, on Hertz-Mindlin, where the step leaves its stability limit: the demo bed on E =
  // 2.4e6 Pa at the paper's dt, which `check` accepts at 4.2 m/s and refuses at 4.4
  // (docs/precision/stability_demo_hertz: 4 m/s ran, 6.3 m/s blew up).
  sim::Case hertz =
      sim::load_case(std::filesystem::path(FLUIDBED_SOURCE_DIR) / "cases" / "demo" / "case.toml");
  hertz.contact.model = sim::ContactModel::hertz;
  hertz.contact.youngs_modulus = 2.4e6;
  sim::derive(hertz);
  const float hertz_cap = app::max_inlet_velocity(hertz);
  EXPECT_GT(hertz_cap, 4.2f);
  EXPECT_LT(hertz_cap, 4.4f);
  EXPECT_EQ(sim::stable_inlet_velocity(c), 0.0);  // the linear law: no such limit
  EXPECT_NE(app::fidelity_line(c).find("demo: dt 0.00019 s = t_c/4.0, gas every 2"),
            std::string::npos)
      << app::fidelity_line(c);
}

// The live plots' ticks: 1, 2 or 5 x 10^k apart, covering the range, at most the number asked.
TEST(UiCharts, TicksAreRoundNumbersInsideTheRange) {
  EXPECT_EQ(app::nice_ticks(0, 4, 5), (std::vector<float>{0, 1, 2, 3, 4}));
  EXPECT_EQ(app::nice_ticks(0, 1450, 4), (std::vector<float>{0, 500, 1000}));
  EXPECT_EQ(app::nice_ticks(11.5f, 13.4f, 5), (std::vector<float>{11.5f, 12.0f, 12.5f, 13.0f}));
  const std::vector<float> small = app::nice_ticks(0.0931f, 0.0944f, 4);
  ASSERT_GE(small.size(), 2u);
  EXPECT_NEAR(small[1] - small[0], 0.0005f, 1e-7f);
  EXPECT_TRUE(app::nice_ticks(1, 1, 4).empty());  // no range: no ticks (the chart pads it)
}

// dP against U: the mean dP per 0.05 m/s bin over the whole run, bins without samples left out.
TEST(UiCharts, DpCurveAveragesEachBinOfU) {
  app::DpCurve c;
  c.add(0.52, 100);
  c.add(0.54, 200);
  c.add(1.01, 50);
  c.add(std::nan(""), 1e6);  // ignored
  c.add(0.7, std::nan(""));  // ignored
  std::vector<float> u, dp;
  c.points(u, dp);
  ASSERT_EQ(u.size(), 2u);
  EXPECT_NEAR(u[0], 0.525, 1e-6);
  EXPECT_NEAR(dp[0], 150, 1e-4);
  EXPECT_NEAR(u[1], 1.025, 1e-6);
  EXPECT_NEAR(dp[1], 50, 1e-4);
  c.clear();
  c.points(u, dp);
  EXPECT_TRUE(u.empty());
}

}  // namespace
