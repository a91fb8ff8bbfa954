# Runs a case that must blow up and checks how `fluidbed run` reports it:
#   cmake -DEXE=fluidbed -DCASE=case.toml -DOUT=dir -P run_blow_up.cmake
# - exit code 3 (a blow-up, not a crash, a refused case (1) or a clean run (0));
# - summary.json: status "blow_up" with a non-empty error naming the blow-up, last_good_time
#   before the simulated time;
# - diagnostics.csv and particles_last_good.csv exist; the last good state has as many lines as
#   the settled bed (header + one per particle) and holds no NaN/inf.
foreach(v EXE CASE OUT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "usage: cmake -DEXE=fluidbed -DCASE=case.toml -DOUT=dir -P run_blow_up.cmake")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${EXE}" run "${CASE}" --out "${OUT}" --no-progress
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc STREQUAL "3")
  message(FATAL_ERROR "fluidbed run exited with '${rc}', expected 3 (blow-up)\n${out}\n${err}")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/../run_checks.cmake)
require_files("${OUT}" summary.json diagnostics.csv particles_settled.csv particles_last_good.csv)
read_summary("${OUT}" blow_up summary)
string(JSON error ERROR_VARIABLE no_error GET "${summary}" error)
if(no_error OR NOT error MATCHES "blow-up at t = ")
  message(FATAL_ERROR "summary.json has no blow-up message: '${error}'")
endif()
string(JSON last_good ERROR_VARIABLE no_last_good GET "${summary}" last_good_time)
string(JSON t_end GET "${summary}" simulated_time)
if(no_last_good OR NOT last_good GREATER 0 OR NOT last_good LESS t_end)
  message(FATAL_ERROR "summary.json: last_good_time '${last_good}' should lie in (0, ${t_end})")
endif()
file(STRINGS "${OUT}/particles_settled.csv" settled_lines)
list(LENGTH settled_lines expected)
file(STRINGS "${OUT}/particles_last_good.csv" lines)
list(LENGTH lines n)
if(NOT n EQUAL expected OR n LESS 2)
  message(FATAL_ERROR "particles_last_good.csv has ${n} lines, particles_settled.csv ${expected}")
endif()
file(READ "${OUT}/particles_last_good.csv" text)
string(TOLOWER "${text}" text)
if(text MATCHES "nan|inf")
  message(FATAL_ERROR "particles_last_good.csv holds a NaN or inf: it is not a good state")
endif()
message(STATUS "blow-up reported as expected (exit 3, last good t = ${last_good} s): ${error}")
