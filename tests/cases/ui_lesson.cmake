# The class demo's lesson machinery, offscreen (EGL): cmake -DEXE= -DCASE= -DSOURCE= -DOUT= -P this.
#  1. The shipped lesson (assets/lessons/fluidization.lesson) parses and starts (quit at once).
#  2. A lesson that ramps U from 0.5 to 1.5 m/s over 0.5 simulated s, with a `say` text holding a
#     ';': the screenshot at run time t records U = 0.5 + (t - 0.05) / 0.5 (+-0.12 m/s: the UI
#     sends a new U once a frame, ~0.02-0.05 s of run time).
#  3. A bad line is refused with exit 2, naming the file and line.
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
set(common ui ${CASE} --offscreen --width 640 --height 360 --no-settle --set gas.model=coupled
    --set gas.cells=[15,20] --set inlet.velocity=0.5 --set column.angle_deg=0)
execute_process(COMMAND ${EXE} ${common} --lesson ${SOURCE}/assets/lessons/fluidization.lesson
                        --script "@0.01:quit"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the shipped lesson did not start (exit ${rc}):\n${out}\n${err}")
endif()

file(WRITE "${OUT}/ramp.lesson" "# a test lesson
@0: u=0.5
@0.05: say=Step one; then step two.
@0.05: ramp=0.5,1.5,0.5
@0.3: screenshot=${OUT}/ramp.png
@0.3: quit
")
# At t_c/20 the tiny bed runs near real time, so a UI frame is ~0.03 s of run time (at the
# paper's dt it runs several times faster than real time and a frame's lag alone is 0.2 m/s).
execute_process(COMMAND ${EXE} ${common} --set time.fidelity=resolved --lesson ${OUT}/ramp.lesson
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/ramp.png.json")
  message(FATAL_ERROR "the ramp lesson failed (exit ${rc}):\n${out}\n${err}")
endif()
file(READ "${OUT}/ramp.png.json" json)
string(JSON u GET "${json}" inlet_velocity)
string(JSON t GET "${json}" run_time)
# The screenshot waits for a view frame, so it may come after 0.3 s: the ramp's value at its own
# run time t is U(t) = 0.5 + (t - 0.05) / 0.5, up to 1.5. The status's U lags the UI by up to a
# frame (a new U is sent once a frame): +-0.12 m/s. A ramp that did not run leaves 0.5; one that
# jumped, 1.5. (In thousandths: CMake's math is integer.)
function(milli out value)
  string(REGEX MATCH "^([0-9]+)(\\.([0-9]*))?" m "${value}")
  set(frac "${CMAKE_MATCH_3}000")
  string(SUBSTRING "${frac}" 0 3 frac)
  math(EXPR v "${CMAKE_MATCH_1} * 1000 + 1${frac} - 1000")
  set(${out} ${v} PARENT_SCOPE)
endfunction()
milli(u_m "${u}")
milli(t_m "${t}")
math(EXPR want "500 + 2 * (${t_m} - 50)")
if(want GREATER 1500)
  set(want 1500)
endif()
math(EXPR off "${u_m} - ${want}")
if(off GREATER 120 OR off LESS -120)
  message(FATAL_ERROR "U at run time ${t} s is ${u} m/s; the ramp gives ${want} mm/s (+-120)")
endif()

file(WRITE "${OUT}/bad.lesson" "@0: u=1.0\n# fine so far\n@1: wobble=3\n")
execute_process(COMMAND ${EXE} ${common} --lesson ${OUT}/bad.lesson
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 2 OR NOT err MATCHES "bad.lesson:3: unknown action 'wobble'")
  message(FATAL_ERROR "a bad lesson line: exit ${rc}, expected 2 naming bad.lesson:3:\n${err}")
endif()
