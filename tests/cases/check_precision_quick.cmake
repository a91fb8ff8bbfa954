# Checks `fluidbed precision tests/cases/precision/case.toml --quick --knobs dt,skin` in OUT:
# the files are there; the study's self-check passed (the neighbour skin moved nothing beyond the
# pouring spread); the dt ladder sees the time step: the paper's dt (t_c/3.7) scatters the
# head-on restitution over the contact phases by more than 0.02 (measured 0.056) and t_c/10 by
# less than it (measured 0.004); the step counts follow dt exactly (t_c/20 takes 5.35x the paper's
# particle-steps per simulated second, to 1%: a count, not a timing).
include(${CMAKE_CURRENT_LIST_DIR}/run_checks.cmake)
require_files("${OUT}" results.json report.md presets.toml wp_restitution_sd.png)
file(READ "${OUT}/results.json" json)
string(JSON self_check GET "${json}" self_check)
if(NOT self_check)
  string(JSON note GET "${json}" self_check_note)
  message(FATAL_ERROR "the study's self-check failed: ${note}")
endif()
string(JSON n LENGTH "${json}" rungs)
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON knob GET "${json}" rungs ${i} knob)
  string(JSON label GET "${json}" rungs ${i} label)
  string(JSON cost GET "${json}" rungs ${i} wall_per_sim)
  if(NOT cost GREATER 0)
    message(FATAL_ERROR "rung ${knob} ${label}: wall_per_sim '${cost}' is not > 0")
  endif()
  if(knob STREQUAL "dt")
    string(JSON e GET "${json}" rungs ${i} errors restitution_sd error)
    string(JSON steps GET "${json}" rungs ${i} pourings 0 particle_steps)
    string(JSON sim GET "${json}" rungs ${i} pourings 0 gas_sim)
    if(label STREQUAL "2e-4 s")
      set(paper_e ${e})
      set(paper_steps ${steps})
      set(paper_sim ${sim})
    elseif(label STREQUAL "t_c/10")
      set(tc10_e ${e})
    elseif(label STREQUAL "t_c/20")
      set(tc20_steps ${steps})
      set(tc20_sim ${sim})
    endif()
  endif()
endforeach()
foreach(v paper_e tc10_e paper_steps tc20_steps)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "results.json: the dt ladder lacks ${v}")
  endif()
endforeach()
if(NOT paper_e GREATER 0.02)
  message(FATAL_ERROR "restitution scatter at the paper's dt ${paper_e}: expected > 0.02")
endif()
if(NOT tc10_e LESS paper_e)
  message(FATAL_ERROR "restitution scatter at t_c/10 ${tc10_e} not below the paper dt's ${paper_e}")
endif()
# (steps_20 / sim_20) / (steps_paper / sim_paper) = 2e-4 / (t_c/20) = 5.35 for t_c = 7.475e-4 s.
set(ratio_script "print((${tc20_steps} / ${tc20_sim}) / (${paper_steps} / ${paper_sim}))")
execute_process(COMMAND python3 -c "${ratio_script}" OUTPUT_VARIABLE ratio
                OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT ratio GREATER 5.29 OR NOT ratio LESS 5.41)
  message(FATAL_ERROR "t_c/20 against the paper's dt: ${ratio}x the particle-steps per simulated s, expected 5.35")
endif()
# Every pouring keeps its sweep (U falling, dP finite and >= 0, u_mf between the lowest and the
# highest U held), and every error's 95% interval agrees with its marks: resolved exactly where
# |delta| > delta_ci, delta_ci = t_0.975(n - 1) delta_se (n = 2 pourings: 12.706).
set(sweep_script "
import json, math, sys
r = json.load(open(sys.argv[1]))
levels = 0
for rung in r['rungs']:
    for p in rung['pourings']:
        s = p['sweep']
        u = [l[0] for l in s]
        assert len(s) >= 4 and u == sorted(u, reverse=True), (rung['label'], u)
        assert all(l[1] is not None and l[1] >= 0 for l in s), (rung['label'], s)
        umf = p['quantities']['umf']
        assert umf is None or min(u) <= umf <= max(u), (rung['label'], umf, u)
        levels += len(s)
    for key, e in rung['errors'].items():
        if e['n'] < 2 or e['delta_se'] is None:
            continue
        assert abs(e['delta_ci'] - 12.7062 * e['delta_se']) <= 1e-9 * (1 + e['delta_ci']), (key, e)
        assert e['resolved'] == (abs(e['delta']) > e['delta_ci']), (key, e)
print(levels)
")
execute_process(COMMAND python3 -c "${sweep_script}" "${OUT}/results.json"
                OUTPUT_VARIABLE sweep_levels ERROR_VARIABLE sweep_error
                OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "results.json: a pouring's sweep or an error's interval is wrong:\n${sweep_error}")
endif()
message(STATUS "precision quick: self-check passed; restitution scatter ${paper_e} (paper dt), ${tc10_e} (t_c/10); steps ratio ${ratio}; ${sweep_levels} sweep levels kept")
