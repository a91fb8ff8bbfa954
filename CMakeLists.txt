# FluidBed: CFD-DEM simulator for inclined gas-fluidized beds.
cmake_minimum_required(VERSION 3.25)
project(fluidbed VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Off by default, so that a build (and its package) runs on any x86-64; the presets that say
# "native" (release, debug and the sanitizer builds) switch it on.
option(FLUIDBED_NATIVE "Optimise for the build machine's CPU (-march=native)" OFF)
option(FLUIDBED_BUILD_APP "Build the fluidbed executable" ON)
# libFuzzer executables of tests/fuzz (clang only; the `fuzz` preset). Builds sim and the fuzz
# targets alone: no render/, app/ or tests/ (the other builds replay the corpus as ctests).
option(FLUIDBED_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; the fuzz preset)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
# MPI spreads the experiments' and the study's units over ranks (mpirun -np N fluidbed ...); on
# where Open MPI's development files are found. Without it everything runs as one process.
find_package(MPI COMPONENTS CXX QUIET)
option(FLUIDBED_MPI "Run the experiments' units over MPI ranks (needs libopenmpi-dev)" ${MPI_CXX_FOUND})
if(FLUIDBED_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "FLUIDBED_MPI=ON but no MPI found: apt-get install libopenmpi-dev, or "
                      "configure with -DFLUIDBED_MPI=OFF")
endif()

# One place for warnings; linked PRIVATE by every target.
add_library(fluidbed_warnings INTERFACE)
target_compile_options(fluidbed_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)

# Kernels: sqrt without errno (lets it vectorise) and fused multiply-add. Results stay deterministic
# for a given binary and thread count; they differ from a -ffp-contract=off build in the last bits.
add_library(fluidbed_arch INTERFACE)
target_compile_options(fluidbed_arch INTERFACE -fno-math-errno -fno-trapping-math -ffp-contract=fast)
if(FLUIDBED_NATIVE)
  target_compile_options(fluidbed_arch INTERFACE -march=native)
endif()

include(CTest)
add_subdirectory(sim)
if(FLUIDBED_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(render)
if(FLUIDBED_BUILD_APP)
  add_subdirectory(app)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# --- Installing: the binary (app/), the cases, the docs; `cpack -G DEB` makes a .deb ---
include(GNUInstallDirs)
install(DIRECTORY cases/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fluidbed/cases)
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fluidbed/assets)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_PACKAGE_NAME fluidbed)
set(CPACK_PACKAGE_VENDOR "FluidBed")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "CFD-DEM simulation of inclined gas-fluidized beds")
set(CPACK_PACKAGE_CONTACT "FluidBed <fluidbed@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The shared libraries the binary links (VTK 9.1, OSMesa, GLFW, ...) become the package's
# dependencies; ffmpeg (movies) is recommended, not required.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg, fonts-dejavu-core")
include(CPack)
