# app: wires sim and render; the command line, headless runs, benchmarks (and later the UI).
add_library(fluidbed_app STATIC
  bench.cpp
  cluster/units.cpp
  cluster/world.cpp
  data_paths.cpp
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
  headless.cpp
  precision/ladders.cpp
  precision/measured_presets.cpp
  precision/measure.cpp
  precision/report.cpp
  precision/stability.cpp
  precision/study.cpp
  precision/tiers.cpp
  precision/unit_store.cpp
  interrupt.cpp
  output_files.cpp
  output_worker.cpp
  palette_file.cpp
  process.cpp
  recording_finisher.cpp
  rerender.cpp
  run_directory.cpp
  runner.cpp
  summary.cpp
  ui_app.cpp
  ui_bench.cpp
  ui_charts.cpp
  ui_layout.cpp
  ui_panel.cpp
  ui_script.cpp
  version.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version_info.cpp
)
# The version, git commit and build type (app/version.h): the source is regenerated at every build
# and rewritten only when one of them changed.
add_custom_target(fluidbed_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/version_info.cpp -DVERSION=${PROJECT_VERSION}
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -P ${PROJECT_SOURCE_DIR}/cmake/version_info.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/version_info.cpp
  VERBATIM)
add_dependencies(fluidbed_app fluidbed_version_info)
target_include_directories(fluidbed_app PUBLIC ${PROJECT_SOURCE_DIR})
# Data (cases/, assets/) is looked for beside the installed binary, then in this source tree.
set_source_files_properties(data_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS FLUIDBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The presets' measured cost and error (docs/precision/presets.toml), built in for `fluidbed check`;
# editing the file reconfigures.
include(${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake)
fluidbed_embed_text(fluidbed_app ${PROJECT_SOURCE_DIR}/docs/precision/presets.toml
                    measured_presets_toml app)
fluidbed_embed_text(fluidbed_app ${PROJECT_SOURCE_DIR}/assets/ui/layout.toml default_ui_layout_toml
                    app)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # Debian's 1.86: one libimgui.a with backends
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
# MPI (app/cluster): the experiments' and the study's units spread over mpirun's ranks.
if(FLUIDBED_MPI)
  target_link_libraries(fluidbed_app PRIVATE MPI::MPI_CXX)
  target_compile_definitions(fluidbed_app PRIVATE FLUIDBED_MPI)
endif()
target_link_libraries(fluidbed_app
  PUBLIC render sim nlohmann_json::nlohmann_json PkgConfig::IMGUI
  PRIVATE PkgConfig::GLFW fluidbed_warnings ${CMAKE_DL_LIBS})

add_executable(fluidbed main.cpp)
target_link_libraries(fluidbed PRIVATE fluidbed_app CLI11::CLI11 fluidbed_warnings)
# The GLEW interposers in render/headless_context.cpp must be exported from the executable.
set_target_properties(fluidbed PROPERTIES ENABLE_EXPORTS ON)

include(GNUInstallDirs)
install(TARGETS fluidbed RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
