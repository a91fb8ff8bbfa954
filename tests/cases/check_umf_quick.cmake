# Checks `fluidbed experiment umf cases/umf_quick/case.toml --quick --angles 0` in OUT: the files
# are there, the numbers finite, and u_mf at 0 deg within 20% of Ergun with the run's own eps_mf
# (the issue's tolerance: a quick sweep of 8 levels held 0.3 s brackets u_mf to +-0.25 m/s, and a
# 0.09 m bed in a 60 mm column feels its walls; measured here 1.89 against 1.86 m/s).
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
message(STATUS "quick u_mf ${umf} +- ${umf_uncertainty} m/s, Ergun ${ergun_umf_g} (eps_mf ${eps_mf}), plateau ${plateau_dp} Pa, ${wall} s")
