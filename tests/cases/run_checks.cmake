# Helpers for the cmake -P scripts that check what `fluidbed run` and `fluidbed precision` wrote.

# Fails unless every file exists in dir.
function(require_files dir)
  foreach(f ${ARGN})
    if(NOT EXISTS "${dir}/${f}")
      message(FATAL_ERROR "fluidbed run did not write ${dir}/${f}")
    endif()
  endforeach()
endfunction()

# Reads dir/summary.json into the variable named by out_var and fails unless its status is
# expected (the error message of the run is shown).
function(read_summary dir expected out_var)
  file(READ "${dir}/summary.json" summary)
  string(JSON status GET "${summary}" status)
  if(NOT status STREQUAL expected)
    string(JSON error ERROR_VARIABLE no_error GET "${summary}" error)
    message(FATAL_ERROR "summary.json status is '${status}', expected '${expected}': ${error}")
  endif()
  set(${out_var} "${summary}" PARENT_SCOPE)
endfunction()

# Runs `FLUIDBED precision CASE STUDY_ARGS --out dir` with the extra flags (the quick study of
# tests/CMakeLists.txt again, as --resume, --plan or --report-only): its stdout into the variable
# out_var; fails with its stderr unless it exits 0. Its stderr is left in <out_var>_err.
function(rerun_precision_study dir out_var)
  execute_process(
    COMMAND "${FLUIDBED}" precision "${CASE}" ${STUDY_ARGS} --out "${dir}" --no-progress ${ARGN}
    RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "fluidbed precision ... ${ARGN} exited ${rc}:\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
  set(${out_var}_err "${err}" PARENT_SCOPE)
endfunction()


# The member `member` (a path, e.g. "label" or "pourings 0 particle_steps") of every rung of the
# study results.json text `json`, in order, into the list named by out_var.
function(rung_members json out_var)
  string(JSON n LENGTH "${json}" rungs)
  math(EXPR last "${n} - 1")
  set(values "")
  foreach(i RANGE ${last})
    string(JSON v GET "${json}" rungs ${i} ${ARGN})
    list(APPEND values "${v}")
  endforeach()
  set(${out_var} "${values}" PARENT_SCOPE)
endfunction()

# Fails unless the JSON text `json` has `expected` entries under the member path given after it.
function(require_json_length json expected)
  string(JSON n LENGTH "${json}" ${ARGN})
  if(NOT n EQUAL expected)
    message(FATAL_ERROR "results.json: ${n} entries in ${ARGN}, expected ${expected}")
  endif()
endfunction()
