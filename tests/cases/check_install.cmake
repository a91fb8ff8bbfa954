# `cmake --install` into a prefix, then the installed binary, started from another directory, finds
# its installed cases: cmake -DBUILD=build-dir -DWORK=dir -P this.
file(REMOVE_RECURSE "${WORK}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${WORK}/prefix"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${out}${err}")
endif()
foreach(f bin/fluidbed share/fluidbed/cases/default/case.toml share/fluidbed/cases/demo/case.toml
          share/doc/fluidbed/README.md share/doc/fluidbed/model.md)
  if(NOT EXISTS "${WORK}/prefix/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
file(MAKE_DIRECTORY "${WORK}/elsewhere")
execute_process(COMMAND "${WORK}/prefix/bin/fluidbed" check cases/demo
                WORKING_DIRECTORY "${WORK}/elsewhere" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "share/fluidbed/cases/demo/case.toml: OK")
  message(FATAL_ERROR "the installed fluidbed did not find its demo case (exit ${rc}):\n${out}${err}")
endif()
