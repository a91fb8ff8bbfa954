# Checks `fluidbed precision tests/cases/precision/case.toml --quick --knobs presets,skin --set
# experiment.ladder_bed=ladder_bed.toml` in OUT: the presets ran on the case's 300-particle bed
# (OUT, no other knob there), the skin ladder on the 200-particle ladder bed tilted to the case's
# 30 degrees (OUT/ladders, no presets there); OUT/results.json names the ladder bed, and
# OUT/report.md reports both: the two beds, the ladder bed's figures (files that exist), its skin
# ladder, and its self-check.
include(${CMAKE_CURRENT_LIST_DIR}/run_checks.cmake)
require_files("${OUT}" results.json report.md presets.toml)
require_files("${OUT}/ladders" results.json report.md wp_restitution_sd.png)
file(READ "${OUT}/results.json" main)
file(READ "${OUT}/ladders/results.json" ladders)
rung_members("${main}" main_knobs knob)
rung_members("${ladders}" ladder_knobs knob)
list(REMOVE_DUPLICATES main_knobs)
list(REMOVE_DUPLICATES ladder_knobs)
if(NOT main_knobs STREQUAL "presets" OR NOT ladder_knobs STREQUAL "skin")
  message(FATAL_ERROR "knobs: '${main_knobs}' on the case's bed (expected presets), "
                      "'${ladder_knobs}' on the ladder bed (expected skin)")
endif()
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
# --plan prices both beds: one plan each, then the two together (and makes no folder).
rerun_precision_study("${OUT}_plan" plan --plan)
string(REGEX MATCHALL "reference beds = [0-9.e+]+ particle steps" totals "${plan}")
list(LENGTH totals n_plans)
if(NOT n_plans EQUAL 2 OR NOT plan MATCHES "\nboth beds: [0-9.e+]+ particle steps; at ")
  message(FATAL_ERROR "--plan: expected two plans and a 'both beds' total:\n${plan}")
endif()
if(EXISTS "${OUT}_plan")
  message(FATAL_ERROR "--plan created ${OUT}_plan")
endif()
