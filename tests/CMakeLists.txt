find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(test_sim
  sim/test_case_loading.cpp
  sim/test_snapshot.cpp
  sim/test_gas.cpp
  sim/test_contact_model.cpp
  sim/test_conservation.cpp
  sim/test_settling.cpp
  sim/test_neighbor_list.cpp
  sim/test_fluidization.cpp
)
target_link_libraries(test_sim PRIVATE sim GTest::gtest_main fluidbed_warnings)
target_compile_definitions(test_sim PRIVATE FLUIDBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_sim DISCOVERY_TIMEOUT 60)

add_executable(test_render render/test_palette.cpp)
target_link_libraries(test_render PRIVATE render GTest::gtest_main fluidbed_warnings)
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60)

# --- Command-line smoke tests (the real executable) ---
if(TARGET fluidbed)
  add_test(NAME cli.check_default COMMAND fluidbed check ${PROJECT_SOURCE_DIR}/cases/default/case.toml)
  set_tests_properties(cli.check_default PROPERTIES PASS_REGULAR_EXPRESSION "stability limit")

  add_test(NAME cli.check_rejects_bad_key
           COMMAND fluidbed check ${PROJECT_SOURCE_DIR}/cases/default/case.toml --set contact.stifness=1)
  set_tests_properties(cli.check_rejects_bad_key PROPERTIES WILL_FAIL TRUE)

  add_test(NAME cli.check_names_the_key
           COMMAND fluidbed check ${PROJECT_SOURCE_DIR}/cases/default/case.toml --set contact.stifness=1)
  set_tests_properties(cli.check_names_the_key PROPERTIES
                       PASS_REGULAR_EXPRESSION "contact.stifness: unknown key; did you mean 'stiffness'")

  set(tiny_out ${CMAKE_CURRENT_BINARY_DIR}/tiny_run)
  add_test(NAME cli.run_tiny
           COMMAND fluidbed run ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny.toml --out ${tiny_out} --no-progress)
  add_test(NAME cli.run_tiny_outputs
           COMMAND ${CMAKE_COMMAND} -DOUT=${tiny_out} -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_run_outputs.cmake)
  set_tests_properties(cli.run_tiny_outputs PROPERTIES DEPENDS cli.run_tiny)
  set_tests_properties(cli.run_tiny PROPERTIES FIXTURES_SETUP tiny_run)
  set_tests_properties(cli.run_tiny_outputs PROPERTIES FIXTURES_REQUIRED tiny_run)
endif()
