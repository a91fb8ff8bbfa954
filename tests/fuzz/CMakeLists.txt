# Fuzz targets (tests/fuzz/README.md). Each fuzz_*.cpp defines LLVMFuzzerTestOneInput.
#  - FLUIDBED_FUZZ=ON (the `fuzz` preset, clang-14): libFuzzer executables fuzz_case, ...
#  - otherwise (BUILD_TESTING): fuzz_*_replay executables that feed the committed corpus
#    (corpus/<target>/) through the same function once; ctest fuzz.replay.<target>.
set(fluidbed_fuzz_targets fuzz_case fuzz_checkpoint fuzz_particles_csv)

foreach(target IN LISTS fluidbed_fuzz_targets)
  if(FLUIDBED_FUZZ)
    add_executable(${target} ${target}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target}_replay ${target}.cpp replay_main.cpp)
    set(target ${target}_replay)
  endif()
  target_link_libraries(${target} PRIVATE sim fluidbed_warnings)
endforeach()

# Writes the checkpoint seeds of corpus/fuzz_checkpoint (a 4-particle bed, cut and flipped
# variants): `make_checkpoint_seeds DIR`.
add_executable(make_checkpoint_seeds make_checkpoint_seeds.cpp)
target_link_libraries(make_checkpoint_seeds PRIVATE sim fluidbed_warnings)

if(NOT FLUIDBED_FUZZ)
  foreach(target IN LISTS fluidbed_fuzz_targets)
    add_test(NAME fuzz.replay.${target}
             COMMAND ${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz.replay.${target} PROPERTIES TIMEOUT 300)
  endforeach()
endif()
