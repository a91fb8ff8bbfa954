#include "app/studies/experiments/codec.h"

#include "app/run/json_members.h"

#include <memory>

// The sizes below are this platform's (x86-64, libstdc++): a member added to one of these structs
// changes its size and stops the build here, until its FLUIDBED_JSON_MEMBERS list names it.
#if defined(__x86_64__) && defined(__GLIBCXX__)
static_assert(sizeof(sim::UmfFit) == 176 && sizeof(sim::WallSideVoidage) == 64 &&
                  sizeof(sim::BinStats) == 40 && sizeof(sim::GasField) == 168 &&
                  sizeof(sim::Diagnostics) == 240 && sizeof(sim::BubblePath) == 56 &&
                  sizeof(sim::Snapshot) == 1024 && sizeof(sim::GasField3) == 160 &&
                  sizeof(sim::UmfReadouts) == 48,
              "a member was added to a sim result: name it in its FLUIDBED_JSON_MEMBERS below");
static_assert(sizeof(app::UmfLevel) == 104 && sizeof(app::UmfAngle) == 720 &&
                  sizeof(app::MixingSeries) == 152 && sizeof(app::FluidizedAngle) == 336,
              "a member was added to an experiment result: name it in its codec below");
#endif

namespace sim {

void to_json(nlohmann::json& j, const Vec3& v);
void from_json(const nlohmann::json& j, Vec3& v);
void to_json(nlohmann::json& j, const Box& v);
void from_json(const nlohmann::json& j, Box& v);
void to_json(nlohmann::json& j, const GasField& v);
void from_json(const nlohmann::json& j, GasField& v);
void to_json(nlohmann::json& j, const GasField3& v);
void from_json(const nlohmann::json& j, GasField3& v);
void to_json(nlohmann::json& j, const Diagnostics& v);
void from_json(const nlohmann::json& j, Diagnostics& v);
void to_json(nlohmann::json& j, const BubblePath& v);
void from_json(const nlohmann::json& j, BubblePath& v);

FLUIDBED_JSON_MEMBERS(Vec3, x, y, z)
FLUIDBED_JSON_MEMBERS(Box, lx, ly, lz)
FLUIDBED_JSON_MEMBERS(PressureLevel, u, dp, dp_se)
FLUIDBED_JSON_MEMBERS(UmfFit, umf, umf_uncertainty, plateau_dp, plateau_dp_uncertainty,
                      umf_break_uncertainty, plateau_dp_break_uncertainty, break_index, fixed_slope,
                      fixed_quadratic, cov_aa, cov_ab, cov_bb, cost, fixed_chi2_dof,
                      plateau_chi2_dof, weighted, break_in_gap, levels, split_cost)
FLUIDBED_JSON_MEMBERS(UmfReadouts, weight, fit, onset, onset_plateau_dp, onset_levels, spread)
FLUIDBED_JSON_MEMBERS(WallSideVoidage, snapshots, upper_voidage, lower_voidage, ratio, ratio_se,
                      upper_bubble_area, lower_bubble_area, bubble_upper_share)
FLUIDBED_JSON_MEMBERS(BinStats, mean_vy, se_vy, mean_vz, se_vz, count)
FLUIDBED_JSON_MEMBERS(ProfileBin, y, stats)
FLUIDBED_JSON_MEMBERS(FieldCell, y, z, stats)
FLUIDBED_JSON_MEMBERS(GasField, ny, nz, dy, dz, eps, pressure, uy, uz, drag_y, drag_z)
FLUIDBED_JSON_MEMBERS(GasField3, nx, ny, nz, slice, dx, dy, dz, eps, pressure, ux, uy, uz)
FLUIDBED_JSON_MEMBERS(Diagnostics, time, step, kinetic_energy, rotational_energy, rms_speed,
                      max_speed, contacts, wall_contacts, max_overlap, bottom_overlap, bed_height,
                      solid_fraction, voidage, com_x, com_y, com_z, momentum_x, momentum_y,
                      momentum_z, list_builds, inlet_velocity, pressure_drop, eps_mean, eps_min,
                      floor_cells, mass_residual, gas_momentum_y, gas_momentum_z, drag_y, drag_z)
FLUIDBED_JSON_MEMBERS(BubblePath, track, y, z)
// FluidizedAngle::pictures: shared snapshots, written as the snapshots themselves.
void to_json(nlohmann::json& j, const std::shared_ptr<const Snapshot>& s) { j = *s; }
void from_json(const nlohmann::json& j, std::shared_ptr<const Snapshot>& s) {
  s = std::make_shared<const Snapshot>(j.get<Snapshot>());
}

FLUIDBED_JSON_MEMBERS(Snapshot, time, step, dt, angle_deg, inlet_velocity, box, gravity,
                      time_since_gas_on, x, y, z, vx, vy, vz, wx, wy, wz, fx, fy, fz, radius, group,
                      gas, gas3, diagnostics, bubble_paths)

}  // namespace sim

namespace app {

FLUIDBED_JSON_MEMBERS(UmfLevel, u, dp, dp_se, dp_tau_int, dp_se_reliable, dp_se_batch,
                      dp_first_half, dp_second_half, voidage, bed_height, particle_speed,
                      lid_supported, lid_contact)
FLUIDBED_JSON_MEMBERS(UmfAngle, angle_deg, levels, fit, fit_first_half, fit_second_half,
                      umf_uncertainty_statistical, umf_uncertainty_protocol, umf_uncertainty,
                      plateau_dp_uncertainty_statistical, plateau_dp_uncertainty_protocol,
                      plateau_dp_uncertainty, readouts, eps_mf, settled_height, weight_per_area,
                      ergun_g, ergun_g_cos, wen_yu, wall_seconds, settled)
FLUIDBED_JSON_MEMBERS(MixingSeries, seed, settled_height, t, dm, dm_random, lacey,
                      lacey_particles_per_cell, dm_plateau, lacey_plateau, dm_third_quarter,
                      dm_last_quarter)

// FluidizedAngle's pictures are shared snapshots: written as the snapshots themselves.

FLUIDBED_JSON_MEMBERS(FluidizedAngle, angle_deg, seeds, side, snapshots, none, bubbles, slugs,
                      plugs, pictures, heights, profiles, field, field_ny, field_nz, gas_y, gas_u,
                      gas_u_se, gas_z_lo, gas_z_hi, width, mixing, wall_seconds)

}  // namespace app
