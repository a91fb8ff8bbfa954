# sim: the physics. Knows nothing of VTK, ImGui, GL or threads beyond OpenMP.
add_library(sim STATIC
  analysis/bubble_state.cpp
  analysis/bubbles.cpp
  analysis/bubble_volume.cpp
  analysis/fraction.cpp
  analysis/mixing.cpp
  analysis/profiles.cpp
  analysis/regions.cpp
  analysis/restitution.cpp
  analysis/spectrum.cpp
  analysis/statistics.cpp
  analysis/umf.cpp
  analysis/void_kind.cpp
  analysis/voids.cpp
  case.cpp
  fidelity.cpp
  case/contact_numbers.cpp
  case/format.cpp
  case/jets.cpp
  case/parameters.cpp
  case/reader.cpp
  case/to_toml.cpp
  case/validate.cpp
  checkpoint.cpp
  state_check.cpp
  correlations.cpp
  diagnostics.cpp
  gas_step.cpp
  gas_step_3d.cpp
  initial_state.cpp
  run_start.cpp
  hertz.cpp
  snapshot.cpp
  step.cpp
  coupling/interphase_force.cpp
  coupling/interphase_force_3d.cpp
  coupling/void_fraction.cpp
  coupling/void_fraction_3d.cpp
  fluid/band_cholesky.cpp
  fluid/boundaries.cpp
  fluid/boundaries_3d.cpp
  fluid/conjugate_gradient.cpp
  fluid/momentum.cpp
  fluid/momentum_3d.cpp
  fluid/multigrid.cpp
  fluid/pressure_projection.cpp
  fluid/pressure_3d.cpp
  particles/contact_law.cpp
  particles/dem.cpp
  particles/neighbor_list.cpp
  particles/particles.cpp
)
# Moved from app/, which is built without fluidbed_arch: no fused multiply-add here either, so the
# experiments' numbers (batch-mean errors, spreads, void kinds) stay bit for bit those of before.
set_source_files_properties(analysis/statistics.cpp analysis/void_kind.cpp PROPERTIES
                            COMPILE_OPTIONS -ffp-contract=off)
target_include_directories(sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim
  PUBLIC tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX
  PRIVATE Eigen3::Eigen
  PRIVATE fluidbed_warnings fluidbed_arch)
