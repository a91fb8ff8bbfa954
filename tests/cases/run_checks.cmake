# Helpers for the cmake -P scripts that check what `fluidbed run` wrote.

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
