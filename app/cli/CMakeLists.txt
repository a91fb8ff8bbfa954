# app/cli: the command line, one file per subcommand; the `fluidbed` executable (built into
# build/<preset>/app/, where run.sh, the tools and the tests look for it).
add_executable(fluidbed
  bench.cpp
  check.cpp
  command.cpp
  experiment.cpp
  main.cpp
  model_study.cpp
  precision.cpp
  render.cpp
  reproduce.cpp
  run.cpp
  stability.cpp
  study_options.cpp
  ui.cpp
  usage.cpp
)
set_target_properties(fluidbed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
target_link_libraries(fluidbed PRIVATE fluidbed_ui fluidbed_studies fluidbed_run CLI11::CLI11
                      fluidbed_warnings)
# The GLEW interposers in render/headless_context.cpp must be exported from the executable.
set_target_properties(fluidbed PROPERTIES ENABLE_EXPORTS ON)

include(GNUInstallDirs)
install(TARGETS fluidbed RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
