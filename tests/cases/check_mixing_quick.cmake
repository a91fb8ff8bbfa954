# Checks `fluidbed experiment mixing cases/umf_quick/case.toml --quick --angles 10` in OUT: the
# files are there; two pourings, each starting segregated (DM < 0.1 when the gas goes on: the
# boxes A-D hold one group each) and mixing (plateau above the start, below 1; measured ~0.3); a
# seed-to-seed spread.
include(${CMAKE_CURRENT_LIST_DIR}/run_checks.cmake)
require_files("${OUT}" results.json report.md dm_vs_t.png lacey_vs_t.png)
file(READ "${OUT}/results.json" json)
string(JSON seeds GET "${json}" mixing 0 seeds)
if(NOT seeds EQUAL 2)
  message(FATAL_ERROR "${seeds} pourings, expected 2")
endif()
foreach(s 0 1)
  string(JSON plateau GET "${json}" mixing 0 per_seed ${s} dm_plateau)
  if(NOT plateau GREATER 0.1 OR NOT plateau LESS 1)
    message(FATAL_ERROR "pouring ${s}: DM plateau ${plateau}")
  endif()
endforeach()
string(JSON dm0 GET "${json}" mixing_series 0 dm 0)
string(JSON spread GET "${json}" mixing 0 dm_spread)
if(NOT dm0 LESS 0.1 OR NOT spread GREATER 0)
  message(FATAL_ERROR "DM at t = 0: ${dm0}, spread ${spread}")
endif()
message(STATUS "quick mixing at 10 deg ok (spread ${spread})")
