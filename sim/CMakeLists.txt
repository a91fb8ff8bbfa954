# sim: the physics. Knows nothing of VTK, ImGui, GL or threads beyond OpenMP.
add_library(sim STATIC
  analysis.cpp
  case.cpp
  diagnostics.cpp
  mixing.cpp
  snapshot.cpp
  step.cpp
  coupling/interphase_force.cpp
  coupling/void_fraction.cpp
  fluid/band_cholesky.cpp
  fluid/boundaries.cpp
  fluid/gas.cpp
  fluid/momentum.cpp
  fluid/pressure_projection.cpp
  particles/contact_law.cpp
  particles/dem.cpp
  particles/neighbor_list.cpp
  particles/particles.cpp
)
target_include_directories(sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim
  PUBLIC tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX
  PRIVATE Eigen3::Eigen
  PRIVATE fluidbed_warnings fluidbed_arch)
