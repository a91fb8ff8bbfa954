# The command line's conventions, from the outside: cmake -DEXE=fluidbed -DSOURCE=repo -DWORK=dir -P
# this. Each line runs the executable and asserts its exit code and a piece of what it printed.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
function(expect code pattern)
  execute_process(COMMAND "${EXE}" ${ARGN} WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc STREQUAL "${code}")
    message(FATAL_ERROR "fluidbed ${ARGN}: exit ${rc}, expected ${code}\n${out}${err}")
  endif()
  if(NOT "${out}${err}" MATCHES "${pattern}")
    message(FATAL_ERROR "fluidbed ${ARGN}: the output does not match '${pattern}':\n${out}${err}")
  endif()
endfunction()

# 0: --version names the version, the commit and the build type; a case as a folder; a default
# case found from another directory (the build's source tree; installed: PREFIX/share/fluidbed).
expect(0 "^fluidbed [0-9]+\\.[0-9]+\\.[0-9]+ \\(git [^,]+, [A-Za-z]+\\)" --version)
expect(0 "cases/default/case.toml: OK" check "${SOURCE}/cases/default")
expect(0 ": OK" check)
expect(0 "Exit codes: 0 done; 1 usage" --help)
# 1: usage.
expect(1 "fluidbed: unknown command 'frobnicate'; commands are: check, run, bench" frobnicate)
expect(1 "fluidbed bench: unknown command 'fast'; commands are: dem, cfd-dem, render, ui" bench fast)
expect(1 "fluidbed needs a command: check, run" )
expect(1 "fluidbed experiment needs a command: umf, profiles" experiment)
expect(1 "--frobnicate" check --frobnicate)
# 2: a bad case, naming the key.
expect(2 "contact.stifness: unknown key" check --set contact.stifness=1)
expect(2 "no-such-case" check no-such-case)
