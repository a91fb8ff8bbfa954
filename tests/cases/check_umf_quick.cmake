# Checks `fluidbed experiment umf cases/umf_quick/case.toml --quick --angles 0` in OUT: the files
# are there, the numbers finite, and u_mf at 0 deg within 20% of Ergun with the run's own eps_mf
# (the tolerance: a quick sweep of 8 levels held 0.3 s brackets u_mf to +-0.25 m/s, and a
# 0.09 m bed in a 60 mm column feels its walls; measured here 1.89 against 1.86 m/s), and the
# particles at rest in the fixed bed and moving in the fluidized one.
include(${CMAKE_CURRENT_LIST_DIR}/run_checks.cmake)
require_files("${OUT}" results.json report.md dp_vs_u.png)
file(READ "${OUT}/results.json" json)
string(JSON n LENGTH "${json}" umf)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "results.json: ${n} umf entries, expected 1")
endif()
foreach(key umf umf_uncertainty eps_mf plateau_dp ergun_umf_g wen_yu_umf)
  string(JSON v GET "${json}" umf 0 ${key})
  if(NOT v MATCHES "^[0-9.eE+-]+$" OR v MATCHES "nan|inf")
    message(FATAL_ERROR "umf[0].${key} = '${v}' is not a finite number")
  endif()
  set(${key} ${v})
endforeach()
string(JSON wall GET "${json}" wall_seconds)
if(NOT eps_mf GREATER 0.3 OR NOT eps_mf LESS 0.6)
  message(FATAL_ERROR "eps_mf ${eps_mf} outside 0.3-0.6")
endif()
# |u_mf / Ergun - 1| <= 0.2 (if() compares decimal numbers as doubles).
string(JSON ratio GET "${json}" umf 0 umf_over_ergun)
if(NOT ratio GREATER 0.8 OR NOT ratio LESS 1.2)
  message(FATAL_ERROR "u_mf ${umf} m/s is not within 20% of Ergun ${ergun_umf_g} m/s (eps_mf ${eps_mf})")
endif()
# The particles' motion tells a fixed bed from a fluidized one: at 0.5 m/s (a quarter of u_mf) the
# bed is at rest, at 4.5 m/s (2.4 u_mf) the gas keeps it moving. Measured here 0.003 and 1.1 m/s
# (about 0.05 m/s at 2.0 m/s, just above u_mf); the bounds leave a factor of 6 and 10.
string(JSON n_levels LENGTH "${json}" umf 0 levels)
math(EXPR last "${n_levels} - 1")
string(JSON u_first GET "${json}" umf 0 levels 0 u)
string(JSON u_last GET "${json}" umf 0 levels ${last} u)
string(JSON speed_high GET "${json}" umf 0 levels 0 particle_speed)
string(JSON speed_low GET "${json}" umf 0 levels ${last} particle_speed)
if(NOT speed_low LESS 0.02)
  message(FATAL_ERROR "the fixed bed at ${u_last} m/s moves at ${speed_low} m/s rms (expected < 0.02)")
endif()
if(NOT speed_high GREATER 0.1)
  message(FATAL_ERROR "the fluidized bed at ${u_first} m/s moves at ${speed_high} m/s rms (expected > 0.1)")
endif()
message(STATUS "quick u_mf ${umf} +- ${umf_uncertainty} m/s, Ergun ${ergun_umf_g} (eps_mf ${eps_mf}), plateau ${plateau_dp} Pa, ${wall} s")
