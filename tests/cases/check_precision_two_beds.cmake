# Checks `fluidbed precision tests/cases/precision/case.toml --quick --knobs presets,skin --set
# experiment.ladder_bed=ladder_bed.toml` in OUT: the presets ran on the case's 300-particle bed
# (OUT, no other knob there), the skin ladder on the 200-particle ladder bed tilted to the case's
# 30 degrees (OUT/ladders, no presets there); OUT/results.json names the ladder bed, and
# OUT/report.md reports both: the two beds, the ladder bed's figures (files that exist), its skin
# ladder, and its self-check.
include(${CMAKE_CURRENT_LIST_DIR}/run_checks.cmake)
require_files("${OUT}" results.json report.md presets.toml)
require_files("${OUT}/ladders" results.json report.md wp_restitution_sd.png)
function(knobs_of file out_var)
  file(READ "${file}" json)
  string(JSON n LENGTH "${json}" rungs)
  math(EXPR last "${n} - 1")
  set(knobs "")
  foreach(i RANGE ${last})
    string(JSON knob GET "${json}" rungs ${i} knob)
    list(APPEND knobs ${knob})
  endforeach()
  list(REMOVE_DUPLICATES knobs)
  set(${out_var} "${knobs}" PARENT_SCOPE)
endfunction()
knobs_of("${OUT}/results.json" main_knobs)
knobs_of("${OUT}/ladders/results.json" ladder_knobs)
if(NOT main_knobs STREQUAL "presets" OR NOT ladder_knobs STREQUAL "skin")
  message(FATAL_ERROR "knobs: '${main_knobs}' on the case's bed (expected presets), "
                      "'${ladder_knobs}' on the ladder bed (expected skin)")
endif()
file(READ "${OUT}/results.json" main)
file(READ "${OUT}/ladders/results.json" ladders)
string(JSON n_main GET "${main}" particles)
string(JSON n_ladder GET "${ladders}" particles)
string(JSON angle GET "${ladders}" angle_deg)
string(JSON named GET "${main}" ladder_bed particles)
if(NOT n_main EQUAL 300 OR NOT n_ladder EQUAL 200 OR NOT named EQUAL 200 OR NOT angle EQUAL 30)
  message(FATAL_ERROR "beds: ${n_main} particles here, ${n_ladder} (named ${named}) on the "
                      "ladder bed at ${angle} deg; expected 300, 200 at the case's 30 deg")
endif()
file(READ "${OUT}/report.md" report)
foreach(text "**Two beds.**" "## On the 200-particle bed: the ladders" "### skin"
        "![ladders/wp_restitution_sd.png](ladders/wp_restitution_sd.png)"
        "are left out): passed.")
  string(FIND "${report}" "${text}" at)
  if(at LESS 0)
    message(FATAL_ERROR "report.md lacks '${text}'")
  endif()
endforeach()
# --plan prices both beds: one plan each, then the two together.
execute_process(COMMAND ${FLUIDBED} precision ${CASE} ${STUDY_ARGS} --plan
                RESULT_VARIABLE rc OUTPUT_VARIABLE plan ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "--plan exited with ${rc}:\n${plan}\n${err}")
endif()
string(REGEX MATCHALL "reference beds = ([0-9.e+]+) particle steps" totals "${plan}")
string(REGEX MATCH "both beds: ([0-9.e+]+) particle steps" both "${plan}")
set(both ${CMAKE_MATCH_1})
list(LENGTH totals n_plans)
if(NOT n_plans EQUAL 2 OR both STREQUAL "")
  message(FATAL_ERROR "--plan: expected two plans and a 'both beds' total:\n${plan}")
endif()
