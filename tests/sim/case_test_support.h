// Helpers of the case-file tests (test_case_loading.cpp, test_case_toml.cpp,
// test_case_refusals.cpp): the default case's path, the problems a text is refused with, a
// field-by-field comparison of two cases, a file's text, relative closeness.
#pragma once

#include "sim/case.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace case_test {

inline const std::filesystem::path kDefaultCase =
    std::filesystem::path(FLUIDBED_SOURCE_DIR) / "cases" / "default" / "case.toml";

// Every problem of a case text that must fail to load (empty when it loads).
inline std::vector<std::string> problems_of(const std::string& text,
                                            const std::vector<std::string>& overrides = {}) {
  try {
    sim::load_case_string(text, overrides);
  } catch (const sim::CaseError& error) {
    return error.problems();
  }
  return {};
}

// Every field a case file can set; exact comparison (a round trip must not lose a bit).
inline void expect_same_inputs(const sim::Case& a, const sim::Case& b) {
  EXPECT_EQ(a.column.width, b.column.width);
  EXPECT_EQ(a.column.depth, b.column.depth);
  EXPECT_EQ(a.column.height, b.column.height);
  EXPECT_EQ(a.column.angle_deg, b.column.angle_deg);
  EXPECT_EQ(a.particles.count, b.particles.count);
  EXPECT_EQ(a.particles.diameter, b.particles.diameter);
  EXPECT_EQ(a.particles.density, b.particles.density);
  EXPECT_EQ(a.particles.seed, b.particles.seed);
  EXPECT_EQ(a.particles.tracer, b.particles.tracer);
  EXPECT_EQ(a.contact.stiffness, b.contact.stiffness);
  EXPECT_EQ(a.contact.restitution, b.contact.restitution);
  EXPECT_EQ(a.contact.friction, b.contact.friction);
  EXPECT_EQ(a.contact.poisson, b.contact.poisson);
  EXPECT_EQ(a.contact.wall_restitution, b.contact.wall_restitution);
  EXPECT_EQ(a.contact.wall_friction, b.contact.wall_friction);
  EXPECT_EQ(a.contact.front_back_friction, b.contact.front_back_friction);
  EXPECT_EQ(a.contact.rolling_friction, b.contact.rolling_friction);
  EXPECT_EQ(a.contact.tangential_ratio, b.contact.tangential_ratio);
  EXPECT_EQ(a.contact.tangential_damping, b.contact.tangential_damping);
  EXPECT_EQ(a.contact.clamp_normal, b.contact.clamp_normal);
  EXPECT_EQ(a.gas.model, b.gas.model);
  EXPECT_EQ(a.gas.density, b.gas.density);
  EXPECT_EQ(a.gas.viscosity, b.gas.viscosity);
  EXPECT_EQ(a.gas.cells_y, b.gas.cells_y);
  EXPECT_EQ(a.gas.cells_z, b.gas.cells_z);
  EXPECT_EQ(a.gas.cell_size, b.gas.cell_size);
  EXPECT_EQ(a.gas.drag, b.gas.drag);
  EXPECT_EQ(a.gas.eps_floor, b.gas.eps_floor);
  EXPECT_EQ(a.inlet.velocity, b.inlet.velocity);
  ASSERT_EQ(a.inlet.schedule.size(), b.inlet.schedule.size());
  for (std::size_t i = 0; i < a.inlet.schedule.size(); ++i) {
    EXPECT_EQ(a.inlet.schedule[i].t, b.inlet.schedule[i].t) << "schedule[" << i << "]";
    EXPECT_EQ(a.inlet.schedule[i].u, b.inlet.schedule[i].u) << "schedule[" << i << "]";
  }
  ASSERT_EQ(a.inlet.jets.size(), b.inlet.jets.size());
  for (std::size_t i = 0; i < a.inlet.jets.size(); ++i) {
    const sim::InletJet &p = a.inlet.jets[i], &q = b.inlet.jets[i];
    EXPECT_EQ(p.center, q.center) << "jets[" << i << "]";
    EXPECT_EQ(p.width, q.width) << "jets[" << i << "]";
    EXPECT_EQ(p.velocity, q.velocity) << "jets[" << i << "]";
    EXPECT_EQ(p.start, q.start) << "jets[" << i << "]";
    EXPECT_EQ(p.duration, q.duration) << "jets[" << i << "]";
  }
  EXPECT_EQ(a.time.fidelity, b.time.fidelity);
  EXPECT_EQ(a.time.dt, b.time.dt);
  EXPECT_EQ(a.time.end, b.time.end);
  EXPECT_EQ(a.time.gas_every, b.time.gas_every);
  EXPECT_EQ(a.derived.gas_every, b.derived.gas_every);
  EXPECT_EQ(a.fill.packing_fraction, b.fill.packing_fraction);
  EXPECT_EQ(a.fill.max_time, b.fill.max_time);
  EXPECT_EQ(a.fill.rest_velocity, b.fill.rest_velocity);
  EXPECT_EQ(a.fill.max_velocity, b.fill.max_velocity);
  EXPECT_EQ(a.fill.friction, b.fill.friction);
  EXPECT_EQ(a.numerics.skin, b.numerics.skin);
  EXPECT_EQ(a.numerics.threads, b.numerics.threads);
  EXPECT_EQ(a.output.every, b.output.every);
  EXPECT_EQ(a.output.frame_every, b.output.frame_every);
  EXPECT_EQ(a.output.vtk_every, b.output.vtk_every);
  EXPECT_EQ(a.output.width, b.output.width);
  EXPECT_EQ(a.output.height, b.output.height);
  EXPECT_EQ(a.output.colour_by, b.output.colour_by);
  EXPECT_EQ(a.output.view, b.output.view);
  EXPECT_EQ(a.output.voidage_map, b.output.voidage_map);
  EXPECT_EQ(a.output.bubble_eps, b.output.bubble_eps);
  EXPECT_EQ(a.output.movie, b.output.movie);
  EXPECT_EQ(a.output.movie_fps, b.output.movie_fps);
  EXPECT_EQ(a.output.backend, b.output.backend);
  EXPECT_EQ(a.output.vtk_compression, b.output.vtk_compression);
  EXPECT_EQ(a.output.particle_format, b.output.particle_format);
  EXPECT_EQ(a.output.view_height, b.output.view_height);
  EXPECT_EQ(a.experiment.angles, b.experiment.angles);
  EXPECT_EQ(a.experiment.velocity, b.experiment.velocity);
  EXPECT_EQ(a.experiment.warmup, b.experiment.warmup);
  EXPECT_EQ(a.experiment.duration, b.experiment.duration);
  EXPECT_EQ(a.experiment.sample_every, b.experiment.sample_every);
  EXPECT_EQ(a.experiment.seeds, b.experiment.seeds);
  EXPECT_EQ(a.experiment.fluidize_velocity, b.experiment.fluidize_velocity);
  EXPECT_EQ(a.experiment.fluidize_time, b.experiment.fluidize_time);
  EXPECT_EQ(a.experiment.gas_ramp, b.experiment.gas_ramp);
  EXPECT_EQ(a.experiment.umf_levels, b.experiment.umf_levels);
  EXPECT_EQ(a.experiment.umf_hold, b.experiment.umf_hold);
  EXPECT_EQ(a.experiment.umf_skip, b.experiment.umf_skip);
  EXPECT_EQ(a.experiment.umf_seeds, b.experiment.umf_seeds);
  EXPECT_EQ(a.experiment.ladder_bed, b.experiment.ladder_bed);
  EXPECT_EQ(a.derived.dt, b.derived.dt);
  EXPECT_EQ(a.derived.stability_limit, b.derived.stability_limit);
  EXPECT_EQ(a.derived.gas_cell_y, b.derived.gas_cell_y);
  EXPECT_EQ(a.derived.gas_cell_z, b.derived.gas_cell_z);
  EXPECT_EQ(a.derived.umf_ergun, b.derived.umf_ergun);
  EXPECT_EQ(a.derived.terminal_velocity, b.derived.terminal_velocity);
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// Relative closeness, for numbers quoted to a few digits.
inline void expect_near_rel(double actual, double expected, double relative, const char* what) {
  EXPECT_NEAR(actual, expected, std::fabs(expected) * relative) << what;
}

}  // namespace case_test
