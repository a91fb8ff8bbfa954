# `fluidbed bench ui --json` on a small bed: the UI row and, beside it, the same bed and script on
# the simulation thread alone. Checks the JSON the bench prints: one row, the UI drew frames and
# the view rendered, both runs advanced the bed (simulated/wall > 0), and the UI's cost is the
# ratio of the two (1 - ui/alone, so below 1). Speed itself is not asserted: that is the bench's
# output, not a test.
execute_process(
  COMMAND ${EXE} bench ui ${CASE} --seconds 3 --json --set gas.model=coupled
          --set gas.cells=[15,20] --set inlet.velocity=1.0
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fluidbed bench ui exited with ${rc}:\n${out}\n${err}")
endif()
string(JSON n LENGTH "${out}" rows)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one row, got ${n}:\n${out}")
endif()
foreach(key ui_fps view_fps simulated_per_wall_second alone_simulated_per_wall_second)
  string(JSON v GET "${out}" rows 0 ${key})
  if(NOT v GREATER 0)
    message(FATAL_ERROR "${key} = ${v}, expected > 0:\n${out}")
  endif()
endforeach()
string(JSON ui GET "${out}" rows 0 simulated_per_wall_second)
string(JSON alone GET "${out}" rows 0 alone_simulated_per_wall_second)
string(JSON cost GET "${out}" rows 0 ui_cost)
if(NOT cost LESS 1)
  message(FATAL_ERROR "ui_cost = ${cost}, expected 1 - ${ui}/${alone} < 1:\n${out}")
endif()
message(STATUS "bench ui: ${ui} with the UI, ${alone} alone, cost ${cost}")
