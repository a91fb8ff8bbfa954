find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(test_sim
  sim/test_case_loading.cpp
)
target_link_libraries(test_sim PRIVATE sim GTest::gtest_main fluidbed_warnings)
target_compile_definitions(test_sim PRIVATE FLUIDBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_sim DISCOVERY_TIMEOUT 60)
