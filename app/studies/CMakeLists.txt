# app/studies: the paper's experiments and `reproduce` (experiments/), the speed-against-error study
# and the stability map (precision/), their units over MPI ranks (cluster/); no ImGui, no GL.
add_library(fluidbed_studies STATIC
  cluster/units.cpp
  cluster/world.cpp
  experiments/bubbles.cpp
  experiments/codec.cpp
  experiments/fluidized.cpp
  experiments/fraction.cpp
  experiments/jobs.cpp
  experiments/mixing.cpp
  experiments/profiles.cpp
  experiments/reference.cpp
  experiments/report.cpp
  experiments/reproduce.cpp
  experiments/umf.cpp
  experiments/umf_pourings.cpp
  model_study.cpp
  model_study_report.cpp
  precision/ladders.cpp
  precision/measured_presets.cpp
  precision/measure.cpp
  precision/report.cpp
  precision/stability.cpp
  precision/study.cpp
  precision/tiers.cpp
  precision/unit_store.cpp
)
# The presets' measured cost and error (docs/precision/presets.toml), built in for `fluidbed check`;
# editing the file reconfigures.
include(${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake)
fluidbed_embed_text(fluidbed_studies ${PROJECT_SOURCE_DIR}/docs/precision/presets.toml
                    measured_presets_toml app)
# MPI (cluster/): the experiments' and the study's units spread over mpirun's ranks.
if(FLUIDBED_MPI)
  target_link_libraries(fluidbed_studies PRIVATE MPI::MPI_CXX)
  target_compile_definitions(fluidbed_studies PRIVATE FLUIDBED_MPI)
endif()
target_link_libraries(fluidbed_studies PUBLIC fluidbed_run PRIVATE fluidbed_warnings)
