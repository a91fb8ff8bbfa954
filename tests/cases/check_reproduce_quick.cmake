# Checks `fluidbed reproduce --quick --angles 0,30` (the 2,000-particle bed) in OUT: every file of
# the report is there; results.json has umf, mixing, fluidized_fraction, bubbles and wall_seconds
# with finite numbers for both angles; u_mf at 0 deg lies within 20% of Ergun with the run's own
# eps_mf (measured 1.87 against 1.90 m/s); the tilted bed puts its voids on
# the upper-wall side (ratio > 1; measured 1.44) and fluidizes a smaller share of its width than
# the vertical one (measured 0.56 against 1.00); DM starts near 0 (segregated halves) and its
# plateau lies above where it started (mixing happened) and below 1.
include(${CMAKE_CURRENT_LIST_DIR}/run_checks.cmake)
require_files("${OUT}" results.json report.md dp_vs_u.png profile_vz.png profile_vy.png
              velocity_field_30deg.png gas_vz_vs_y.png fraction_vs_angle.png dm_vs_t.png
              lacey_vs_t.png bubbles_0deg_0.png bubbles_30deg_1.png)
file(READ "${OUT}/results.json" json)

function(require_finite value what)
  if(NOT value MATCHES "^-?[0-9.]+([eE][+-]?[0-9]+)?$")
    message(FATAL_ERROR "${what} = '${value}' is not a finite number")
  endif()
endfunction()

string(JSON wall GET "${json}" wall_seconds)
require_finite("${wall}" wall_seconds)
foreach(key_fields IN ITEMS "umf;umf,umf_uncertainty,eps_mf,plateau_dp"
                            "mixing;dm_plateau,dm_spread,lacey_plateau"
                            "fluidized_fraction;fraction"
                            "bubbles;upper_to_lower_voidage_ratio")
  list(GET key_fields 0 key)
  list(GET key_fields 1 fields)
  string(REPLACE "," ";" fields "${fields}")
  string(JSON n LENGTH "${json}" ${key})
  if(NOT n EQUAL 2)
    message(FATAL_ERROR "results.json: ${n} ${key} entries, expected 2 (0 and 30 deg)")
  endif()
  foreach(i 0 1)
    string(JSON angle GET "${json}" ${key} ${i} angle_deg)
    foreach(f ${fields})
      string(JSON v GET "${json}" ${key} ${i} ${f})
      require_finite("${v}" "${key}[${angle} deg].${f}")
    endforeach()
  endforeach()
endforeach()

string(JSON ratio GET "${json}" umf 0 umf_over_ergun)
string(JSON umf GET "${json}" umf 0 umf)
if(NOT ratio GREATER 0.8 OR NOT ratio LESS 1.2)
  message(FATAL_ERROR "u_mf(0 deg) ${umf} m/s is not within 20% of Ergun (ratio ${ratio})")
endif()
string(JSON side GET "${json}" bubbles 1 upper_to_lower_voidage_ratio)
if(NOT side GREATER 1.0)
  message(FATAL_ERROR "30 deg: upper/lower voidage ${side}, expected > 1")
endif()
string(JSON f0 GET "${json}" fluidized_fraction 0 fraction)
string(JSON f30 GET "${json}" fluidized_fraction 1 fraction)
if(f0 LESS 0 OR f0 GREATER 1 OR f30 LESS 0 OR NOT f30 LESS f0)
  message(FATAL_ERROR "fluidized fraction ${f0} (0 deg), ${f30} (30 deg): expected in [0, 1], "
                      "smaller when tilted")
endif()
foreach(i 0 1)
  string(JSON dm0 GET "${json}" mixing_series ${i} dm 0)
  string(JSON plateau GET "${json}" mixing ${i} dm_plateau)
  if(NOT dm0 LESS 0.1 OR NOT plateau GREATER dm0 OR NOT plateau LESS 1)
    message(FATAL_ERROR "mixing[${i}]: DM starts at ${dm0}, plateau ${plateau}")
  endif()
endforeach()
message(STATUS "reproduce --quick: u_mf(0) ${umf} m/s (x${ratio} Ergun), fraction ${f0} / ${f30}, "
               "upper/lower voidage at 30 deg ${side}, ${wall} s")
