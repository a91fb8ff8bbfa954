# app/run: a headless run from start to its files (run directory, summary, output worker, recording,
# interrupts, re-rendering, the benchmarks of a run); no ImGui, no GLFW.
add_library(fluidbed_run STATIC
  bench.cpp
  data_paths.cpp
  headless.cpp
  interrupt.cpp
  output_files.cpp
  output_worker.cpp
  palette_file.cpp
  process.cpp
  recording_finisher.cpp
  rerender.cpp
  run_checkpoint.cpp
  run_directory.cpp
  summary.cpp
  version.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version_info.cpp
)
# The version, git commit and build type (app/run/version.h): the source is regenerated at every
# build and rewritten only when one of them changed.
add_custom_target(fluidbed_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/version_info.cpp -DVERSION=${PROJECT_VERSION}
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -P ${PROJECT_SOURCE_DIR}/cmake/version_info.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/version_info.cpp
  VERBATIM)
add_dependencies(fluidbed_run fluidbed_version_info)
target_include_directories(fluidbed_run PUBLIC ${PROJECT_SOURCE_DIR})
# Data (cases/, assets/) is looked for beside the installed binary, then in this source tree.
set_source_files_properties(data_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS FLUIDBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fluidbed_run
  PUBLIC render sim nlohmann_json::nlohmann_json
  PRIVATE fluidbed_warnings)
