# The study's plan (`--plan`): it runs nothing and writes nothing, lists the quick study's distinct
# settings (4 units x 2 pourings: dt 2e-4 s, t_c/10, t_c/20 shared by the skin's 0.5 d, skin 1 d),
# and its particle steps for the reference unit (no pour of its own) equal those the quick study in
# OUT counted for its gas phases (to 1%: the plan rounds to 3 digits); none is stored in a new folder,
# all 8 in OUT.
# FLUIDBED, CASE, STUDY_ARGS: the program, the study's case and options; OUT: the study's folder
# (read, not changed).
set(dir "${OUT}_plan")
file(REMOVE_RECURSE "${dir}")
include(${CMAKE_CURRENT_LIST_DIR}/run_checks.cmake)
rerun_precision_study("${dir}" plan --plan)
if(EXISTS "${dir}")
  message(FATAL_ERROR "--plan created ${dir}")
endif()
if(NOT plan MATCHES "total: 4 units x 2 pourings \\+ 2 reference beds = [0-9.e+]+ particle steps; at 3.9e\\+06 particle steps/s a unit, 2 at a time: [0-9]+ (s|min|h)")
  message(FATAL_ERROR "the plan's total line is not there:\n${plan}")
endif()
foreach(rung "dt 2e-4 s" "dt t_c/10" "dt t_c/20, skin 0.5 d" "skin 1 d")
  string(FIND "${plan}" "  ${rung}\n" at)
  if(at LESS 0)
    message(FATAL_ERROR "the plan has no unit for '${rung}':\n${plan}")
  endif()
endforeach()
if(NOT plan MATCHES "\n +[0-9]+ +[0-9.e-]+ +1 +[0-9.]+ +([0-9.e+]+) +0/2  dt t_c/20, skin 0.5 d\n")
  message(FATAL_ERROR "cannot read the reference unit's particle steps:\n${plan}")
endif()
set(planned "${CMAKE_MATCH_1}")
file(READ "${OUT}/results.json" results)
rung_members("${results}" labels label)
rung_members("${results}" steps pourings 0 particle_steps)
list(FIND labels "t_c/20" at)
if(at LESS 0)
  message(FATAL_ERROR "${OUT}/results.json has no rung t_c/20")
endif()
list(GET steps ${at} counted)
# Within 1% (if() compares numbers as doubles, "1.69e+07" included; math() is integer only).
string(REGEX REPLACE "\\..*$" "" counted_int "${counted}")
math(EXPR low "${counted_int} - ${counted_int} / 100")
math(EXPR high "${counted_int} + ${counted_int} / 100")
if(planned LESS low OR planned GREATER high)
  message(FATAL_ERROR "the plan gives ${planned} particle steps for the reference unit; the study counted ${counted}")
endif()
if(plan MATCHES "stored:")
  message(FATAL_ERROR "a plan into an empty folder claims stored units:\n${plan}")
endif()
# On the finished study's own folder (read, not written) every unit x pouring is stored, so
# --resume would run nothing.
rerun_precision_study("${OUT}" stored --plan)
string(REGEX MATCHALL "\n +[0-9]+ +[0-9.e-]+ +[0-9]+ +[0-9.]+ +[0-9.e+]+ +2/2  " full "${stored}")
list(LENGTH full n_full)
if(NOT n_full EQUAL 4 OR NOT stored MATCHES "\nstored: 8 of 8 unit x pourings in [^\n]+ for these settings; --resume runs the rest \\(about 0 s\\)\n")
  message(FATAL_ERROR "the plan on the finished study does not find its 8 stored units:\n${stored}")
endif()
message(STATUS "plan: 4 units; the reference unit's ${planned} particle steps against ${counted} counted; 8 of 8 stored in the finished study")
