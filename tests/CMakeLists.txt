find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(test_sim
  sim/test_case_loading.cpp
  sim/test_case_refusals.cpp
  sim/test_output_refusals.cpp
  sim/test_case_toml.cpp
  sim/test_parameters.cpp
  sim/test_checkpoint.cpp
  sim/test_checkpoint_crafted.cpp
  sim/test_gas_beside.cpp
  sim/test_initial_state.cpp
  sim/test_snapshot.cpp
  sim/test_gas.cpp
  sim/test_gas_3d.cpp
  sim/test_contact_model.cpp
  sim/test_hertz_mindlin.cpp
  sim/test_conservation.cpp
  sim/test_settling.cpp
  sim/test_neighbor_list.cpp
  sim/test_fluidization.cpp
  sim/test_mixing.cpp
  sim/test_analysis.cpp
  sim/test_umf.cpp
  sim/test_statistics.cpp
  sim/test_voids.cpp
  sim/test_bubbles.cpp
  sim/test_bubble_volume.cpp
  sim/test_precision_measures.cpp
  sim/test_inlet_jets.cpp
)
target_link_libraries(test_sim PRIVATE sim Eigen3::Eigen GTest::gtest_main fluidbed_warnings)
target_compile_definitions(test_sim PRIVATE FLUIDBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_sim DISCOVERY_TIMEOUT 60)

# The fuzz targets replay their committed corpus (fuzz.replay.<target>; tests/fuzz/README.md).
add_subdirectory(fuzz)

add_executable(test_render render/test_palette.cpp
  render/test_layout.cpp
  render/test_chart.cpp
  render/test_scene.cpp
  render/test_export.cpp
  render/test_export_failures.cpp
  render/test_export_readers.cpp
)
# test_export also reads the files back with VTK's own XML readers, as ParaView does.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
target_link_libraries(test_render PRIVATE render VTK::CommonCore VTK::CommonDataModel VTK::IOXML
                      GTest::gtest_main fluidbed_warnings)
target_compile_definitions(test_render PRIVATE FLUIDBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The GLEW interposers in render/headless_context.cpp must be exported from the executable.
set_target_properties(test_render PROPERTIES ENABLE_EXPORTS ON)
# Mesa and VTK keep allocations alive until exit (caches, the llvmpipe JIT): not our leaks.
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

add_executable(test_app app/test_cluster.cpp app/test_output_worker.cpp app/test_process.cpp app/test_runner.cpp
  app/test_ui_panel.cpp
  app/test_ui_layout.cpp
  app/test_experiments.cpp
  app/test_run_directory.cpp
  app/test_interrupt.cpp
  app/test_precision_errors.cpp
)
target_link_libraries(test_app PRIVATE fluidbed_ui fluidbed_studies fluidbed_run GTest::gtest_main fluidbed_warnings)
target_compile_definitions(test_app PRIVATE FLUIDBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(test_app PROPERTIES ENABLE_EXPORTS ON)
gtest_discover_tests(test_app DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

# --- Command-line smoke tests (the real executable) ---
if(TARGET fluidbed)
  add_test(NAME cli.check_default COMMAND fluidbed check ${PROJECT_SOURCE_DIR}/cases/default/case.toml)
  set_tests_properties(cli.check_default PROPERTIES PASS_REGULAR_EXPRESSION "stability limit")

  add_test(NAME cli.check_rejects_bad_key
           COMMAND fluidbed check ${PROJECT_SOURCE_DIR}/cases/default/case.toml --set contact.stifness=1)
  set_tests_properties(cli.check_rejects_bad_key PROPERTIES WILL_FAIL TRUE)

  add_test(NAME cli.check_names_the_key
           COMMAND fluidbed check ${PROJECT_SOURCE_DIR}/cases/default/case.toml --set contact.stifness=1)
  set_tests_properties(cli.check_names_the_key PROPERTIES
                       PASS_REGULAR_EXPRESSION "contact.stifness: unknown key; did you mean 'stiffness'")

  # Exit codes, --version, unknown commands, a case given as a folder (tests/cases/check_cli.cmake).
  add_test(NAME cli.conventions
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:fluidbed> -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_conventions
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_cli.cmake)
  # cmake --install, then the installed binary finds its cases from another directory.
  add_test(NAME cli.install
           COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_test
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_install.cmake)

  set(tiny_out ${CMAKE_CURRENT_BINARY_DIR}/tiny_run)
  add_test(NAME cli.run_tiny
           COMMAND fluidbed run ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny.toml --out ${tiny_out} --no-progress --force)
  add_test(NAME cli.run_tiny_outputs
           COMMAND ${CMAKE_COMMAND} -DOUT=${tiny_out} -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_run_outputs.cmake)
  set_tests_properties(cli.run_tiny_outputs PROPERTIES DEPENDS cli.run_tiny)
  set_tests_properties(cli.run_tiny PROPERTIES FIXTURES_SETUP tiny_run)
  set_tests_properties(cli.run_tiny_outputs PROPERTIES FIXTURES_REQUIRED tiny_run)

  # The bubble tracker of a run with coupled gas: bubbles.csv and summary.json "bubbles" for the
  # 3 output snapshots (the gas on, t = 10 and 20 ms of the run).
  set(bubbles_out ${CMAKE_CURRENT_BINARY_DIR}/tiny_bubbles)
  add_test(NAME cli.run_tiny_bubbles
           COMMAND fluidbed run ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny.toml --out ${bubbles_out}
                   --no-progress --force --set gas.model=coupled --set gas.cells=[15,20]
                   --set inlet.velocity=1.0)
  add_test(NAME cli.run_tiny_bubbles_outputs
           COMMAND ${CMAKE_COMMAND} -DOUT=${bubbles_out} -DSNAPSHOTS=3
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_bubble_outputs.cmake)
  set_tests_properties(cli.run_tiny_bubbles PROPERTIES FIXTURES_SETUP tiny_bubbles)
  set_tests_properties(cli.run_tiny_bubbles_outputs PROPERTIES FIXTURES_REQUIRED tiny_bubbles)

  # Frames, movie and ParaView files from a run with gas (EGL), then re-rendered from the VTK
  # files with other view options (OSMesa): 5 output times (t = 0, 5, 10, 15, 20 ms of the run).
  set(render_out ${CMAKE_CURRENT_BINARY_DIR}/tiny_render)
  add_test(NAME cli.run_tiny_frames
           COMMAND fluidbed run ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny.toml --out ${render_out}
                   --no-progress --force --set gas.model=coupled --set gas.cells=[15,20] --set inlet.velocity=1.0
                   --set output.frame_every=0.005 --set output.vtk_every=0.005
                   --set output.resolution=[320,180] --set output.backend=egl)
  add_test(NAME cli.run_tiny_frames_outputs
           COMMAND ${CMAKE_COMMAND} -DOUT=${render_out} -DFRAMES=5
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_render_outputs.cmake)
  add_test(NAME cli.render_from_vtk
           COMMAND fluidbed render ${render_out} --colour-by speed --view column
                   --resolution 200x300 --backend osmesa --no-progress)
  add_test(NAME cli.render_from_vtk_outputs
           COMMAND ${CMAKE_COMMAND} -DOUT=${render_out} -DFRAMES=5 -DRERENDER=ON
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_render_outputs.cmake)
  # The ParaView script the run wrote beside its series is valid Python.
  find_program(PYTHON3 python3)
  if(PYTHON3)
    add_test(NAME cli.paraview_script_parses
             COMMAND ${PYTHON3} -c "import ast,sys; ast.parse(open(sys.argv[1]).read())"
                     ${render_out}/vtk/open_in_paraview.py)
    set_tests_properties(cli.paraview_script_parses PROPERTIES FIXTURES_REQUIRED tiny_frames)
  endif()
  add_test(NAME cli.render_without_vtk_names_the_key
           COMMAND fluidbed render ${CMAKE_CURRENT_SOURCE_DIR}/cases --no-progress)
  set_tests_properties(cli.render_without_vtk_names_the_key PROPERTIES
                       PASS_REGULAR_EXPRESSION "output.vtk_every")
  set_tests_properties(cli.run_tiny_frames PROPERTIES FIXTURES_SETUP tiny_frames)
  set_tests_properties(cli.run_tiny_frames_outputs cli.render_from_vtk PROPERTIES
                       FIXTURES_REQUIRED tiny_frames)
  set_tests_properties(cli.render_from_vtk PROPERTIES FIXTURES_SETUP tiny_rerender)
  set_tests_properties(cli.render_from_vtk_outputs PROPERTIES FIXTURES_REQUIRED
                       "tiny_frames;tiny_rerender")
  # The experiments end to end on the quick bed: `fluidbed experiment NAME --quick`, then
  # tests/cases/check_NAME_quick.cmake on its output. u_mf: files, finite numbers, u_mf(0 deg)
  # within 20% of Ergun with the run's own eps_mf; mixing: two pourings that start segregated and
  # mix. Bubbles, profiles and fraction run the same code as `reproduce` (below).
  foreach(exp_angles IN ITEMS "umf;0" "mixing;10")
    list(GET exp_angles 0 exp)
    list(GET exp_angles 1 angles)
    set(exp_out ${CMAKE_CURRENT_BINARY_DIR}/${exp}_quick)
    add_test(NAME cli.experiment_${exp}_quick
             COMMAND fluidbed experiment ${exp} ${PROJECT_SOURCE_DIR}/cases/umf_quick/case.toml
                     --quick --angles ${angles} --out ${exp_out} --no-progress --force
                     --set numerics.threads=1)
    add_test(NAME cli.experiment_${exp}_quick_results
             COMMAND ${CMAKE_COMMAND} -DOUT=${exp_out}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_${exp}_quick.cmake)
    set_tests_properties(cli.experiment_${exp}_quick PROPERTIES FIXTURES_SETUP ${exp}_quick
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    set_tests_properties(cli.experiment_${exp}_quick_results PROPERTIES
                         FIXTURES_REQUIRED ${exp}_quick)
  endforeach()

  # `fluidbed precision --quick` end to end on a 300-particle bed (tests/cases/precision): the
  # study's self-check (skin) and the dt ladder against the contact physics. (The presets knob is
  # the same machinery; its committed table is read by cli.check_prints_measured_preset.)
  set(precision_quick_args --quick --knobs dt,skin --set fill.max_time=0.6)
  add_test(NAME cli.precision_quick
           COMMAND fluidbed precision ${CMAKE_CURRENT_SOURCE_DIR}/cases/precision/case.toml
                   ${precision_quick_args} --out ${CMAKE_CURRENT_BINARY_DIR}/precision_quick
                   --no-progress --force)
  add_test(NAME cli.precision_quick_results
           COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/precision_quick
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_precision_quick.cmake)
  set_tests_properties(cli.precision_quick PROPERTIES FIXTURES_SETUP precision_quick
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  set_tests_properties(cli.precision_quick_results PROPERTIES FIXTURES_REQUIRED precision_quick)
  # The same study again, each from a copy of its folder (tests/cases/check_precision_NAME.cmake):
  #   resume: interrupted (a unit file removed, one damaged), it resumes to the same numbers;
  #   plan: --plan lists its units and the particle steps the study then counted;
  #   report_only: the report and figures redrawn from results.json alone, numbers and date kept.
  string(REPLACE ";" "\\;" precision_quick_list "${precision_quick_args}")
  foreach(t resume plan report_only)
    add_test(NAME cli.precision_${t}
             COMMAND ${CMAKE_COMMAND} -DFLUIDBED=$<TARGET_FILE:fluidbed>
                     -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/precision/case.toml
                     -DSTUDY_ARGS=${precision_quick_list}
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/precision_quick
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_precision_${t}.cmake)
    set_tests_properties(cli.precision_${t} PROPERTIES FIXTURES_REQUIRED precision_quick
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endforeach()
  # A case with experiment.ladder_bed: the presets on its bed, the other ladders on the ladder bed
  # tilted to its angle, one report of both (tests/cases/check_precision_two_beds.cmake).
  set(two_beds_args --quick --knobs presets,skin --set fill.max_time=0.6
      --set experiment.ladder_bed=ladder_bed.toml)
  add_test(NAME cli.precision_two_beds
           COMMAND fluidbed precision ${CMAKE_CURRENT_SOURCE_DIR}/cases/precision/case.toml
                   ${two_beds_args} --out ${CMAKE_CURRENT_BINARY_DIR}/precision_two_beds
                   --no-progress --force)
  string(REPLACE ";" "\\;" two_beds_list "${two_beds_args}")
  add_test(NAME cli.precision_two_beds_results
           COMMAND ${CMAKE_COMMAND} -DFLUIDBED=$<TARGET_FILE:fluidbed>
                   -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/precision/case.toml
                   -DSTUDY_ARGS=${two_beds_list}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/precision_two_beds
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_precision_two_beds.cmake)
  set_tests_properties(cli.precision_two_beds PROPERTIES FIXTURES_SETUP precision_two_beds
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  set_tests_properties(cli.precision_two_beds_results PROPERTIES
                       FIXTURES_REQUIRED precision_two_beds ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  # The stability map on the same bed (coarse grid): every point that blows up or gains energy must
  # be one `check` refuses or warns of as a plug striking the lid (exit 3 otherwise), and the grid
  # must hold such points: dt at 2x the packed-bed limit blows up, gas_every 8 at 16 m/s (CFL 8.5),
  # and on the lid ladder 14.6 m/s (the plug strikes the lid at 5.9 m/s; check warns) and 23.7 m/s
  # (refused: pressed on the lid by 0.34 d).
  add_test(NAME cli.stability_quick
           COMMAND fluidbed stability ${CMAKE_CURRENT_SOURCE_DIR}/cases/precision/case.toml --quick
                   --set fill.max_time=0.6 --out ${CMAKE_CURRENT_BINARY_DIR}/stability_quick
                   --no-progress)
  set_tests_properties(cli.stability_quick PROPERTIES PASS_REGULAR_EXPRESSION
                       "stability: 10 points, ([2-9]|10) fail \\(blow up or gain energy\\), 0 of them accepted by check without a word")
  # The bubble scenes load as committed (their jets against the grid, the CFL of the jet).
  foreach(scene bubble_injection bubble_jet bubbling_bed bubbling_bed_30)
    add_test(NAME cli.check_scene.${scene}
             COMMAND fluidbed check ${PROJECT_SOURCE_DIR}/cases/${scene}/case.toml)
  endforeach()
  # `fluidbed check` prints the measured cost and error of the case's preset.
  add_test(NAME cli.check_prints_measured_preset
           COMMAND fluidbed check ${PROJECT_SOURCE_DIR}/cases/default/case.toml
                   --set time.fidelity=demo)
  set_tests_properties(cli.check_prints_measured_preset PROPERTIES PASS_REGULAR_EXPRESSION
                       "Measured for time.fidelity = \"demo\" \\(docs/precision/presets.toml, [0-9-]+, 20000 particles, 30 deg, 5 pourings, the model study's 2 m bed with k_t = 2/7 k_n, the measured bed nearest this case's 20000 particles.*10.50 wall s per simulated s \\(1.14x the speed of \"paper\"\\)")
  # ... from the study of the bed nearest the case's: the 2,000-particle bed for cases/umf_quick.
  add_test(NAME cli.check_prints_the_nearest_beds_preset
           COMMAND fluidbed check ${PROJECT_SOURCE_DIR}/cases/umf_quick/case.toml
                   --set time.fidelity=movie)
  set_tests_properties(cli.check_prints_the_nearest_beds_preset PROPERTIES PASS_REGULAR_EXPRESSION
                       "\"movie\" \\(docs/precision/presets.toml, [0-9-]+, 2000 particles, 30 deg, 3 pourings, cases/umf_quick with Mindlin's k_t, the measured bed nearest this case's 2000 particles")

  # `fluidbed reproduce --quick` end to end: every file, finite numbers, u_mf(0 deg) within 20% of
  # Ergun, voids on the upper-wall side and a smaller fluidized fraction at 30 deg, DM rising.
  add_test(NAME cli.reproduce_quick
           COMMAND fluidbed reproduce ${PROJECT_SOURCE_DIR}/cases/umf_quick/case.toml --quick
                   --angles 0,30 --out ${CMAKE_CURRENT_BINARY_DIR}/reproduce_quick --no-progress --force)
  add_test(NAME cli.reproduce_quick_results
           COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/reproduce_quick
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_reproduce_quick.cmake)
  set_tests_properties(cli.reproduce_quick PROPERTIES FIXTURES_SETUP reproduce_quick
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  set_tests_properties(cli.reproduce_quick_results PROPERTIES FIXTURES_REQUIRED reproduce_quick)

  # The model study's machinery on the quick bed: two settings, one pouring each.
  add_test(NAME cli.model_study_quick
           COMMAND fluidbed model-study ${PROJECT_SOURCE_DIR}/cases/umf_quick/case.toml --quick
                   --seeds 1 --settings reconstruction,ramp
                   --out ${CMAKE_CURRENT_BINARY_DIR}/model_study_quick --no-progress --force)
  add_test(NAME cli.model_study_quick_results
           COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/model_study_quick
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_model_study_quick.cmake)
  set_tests_properties(cli.model_study_quick PROPERTIES FIXTURES_SETUP model_study_quick
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  set_tests_properties(cli.model_study_quick_results PROPERTIES FIXTURES_REQUIRED model_study_quick)

  # Over MPI ranks (app/cluster): the scheduler on 2 and 3 ranks (units spread, longest first,
  # results exact everywhere, a failed unit named while the others finish), and the quick
  # reproduction on 2 ranks giving the serial run's results.json numbers (cli.reproduce_quick).
  if(FLUIDBED_MPI AND MPIEXEC_EXECUTABLE)
    add_executable(cluster_units mpi/cluster_units_main.cpp)
    target_link_libraries(cluster_units PRIVATE fluidbed_studies fluidbed_warnings)
    set_target_properties(cluster_units PROPERTIES ENABLE_EXPORTS ON)
    add_executable(results_equal mpi/results_equal.cpp)
    target_link_libraries(results_equal PRIVATE nlohmann_json::nlohmann_json fluidbed_warnings)
    # Open MPI refuses root without the first two; in a container its shared-memory transport
    # may not attach to another process (ptrace): copy through the buffer instead. LeakSanitizer
    # reports Open MPI's own allocations.
    set(mpi_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
                OMPI_MCA_btl_vader_single_copy_mechanism=none ASAN_OPTIONS=detect_leaks=0)
    foreach(np 2 3)
      add_test(NAME mpi.units_np${np}
               COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
                       $<TARGET_FILE:cluster_units>)
      set_tests_properties(mpi.units_np${np} PROPERTIES ENVIRONMENT "${mpi_env}")
    endforeach()
    add_test(NAME mpi.reproduce_quick_np2
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
                     $<TARGET_FILE:fluidbed> reproduce ${PROJECT_SOURCE_DIR}/cases/umf_quick/case.toml
                     --quick --angles 0,30 --out ${CMAKE_CURRENT_BINARY_DIR}/reproduce_quick_mpi
                     --no-progress --force)
    set_tests_properties(mpi.reproduce_quick_np2 PROPERTIES ENVIRONMENT "${mpi_env}"
                         FIXTURES_SETUP reproduce_quick_mpi)
    add_test(NAME mpi.reproduce_quick_matches_serial
             COMMAND results_equal ${CMAKE_CURRENT_BINARY_DIR}/reproduce_quick/results.json
                     ${CMAKE_CURRENT_BINARY_DIR}/reproduce_quick_mpi/results.json)
    set_tests_properties(mpi.reproduce_quick_matches_serial PROPERTIES
                         FIXTURES_REQUIRED "reproduce_quick;reproduce_quick_mpi")
  endif()

  # The interactive app: without a display it says what to do; under Xvfb it runs a script.
  add_test(NAME cli.ui_without_display_names_xvfb
           COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:fluidbed> ui
                   ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny.toml)
  set_tests_properties(cli.ui_without_display_names_xvfb PROPERTIES
                       PASS_REGULAR_EXPRESSION "xvfb-run.*fluidbed run CASE --out DIR")
  add_test(NAME cli.ui_script_names_a_bad_slice
           COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:fluidbed> ui
                   ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny.toml --script "1:slice=back")
  set_tests_properties(cli.ui_script_names_a_bad_slice PROPERTIES
                       PASS_REGULAR_EXPRESSION "1:slice=back.*slice=X \\(m through the depth")
  add_test(NAME cli.ui_offscreen_snapshot
           COMMAND ${CMAKE_COMMAND} -DOFFSCREEN=ON -DEXE=$<TARGET_FILE:fluidbed>
                   -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny.toml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/ui_offscreen
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/ui_smoke.cmake)
  set_tests_properties(cli.ui_offscreen_snapshot PROPERTIES
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" RUN_SERIAL TRUE)
  add_test(NAME cli.ui_lesson
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:fluidbed>
                   -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny.toml -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/ui_lesson
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/ui_lesson.cmake)
  set_tests_properties(cli.ui_lesson PROPERTIES
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" RUN_SERIAL TRUE)
  add_test(NAME cli.bench_ui_json
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:fluidbed>
                   -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny.toml
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_bench_ui.cmake)
  set_tests_properties(cli.bench_ui_json PROPERTIES
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" RUN_SERIAL TRUE)
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    add_test(NAME cli.ui_smoke_under_xvfb
             COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN} -DEXE=$<TARGET_FILE:fluidbed>
                     -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny.toml
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/ui_smoke
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/ui_smoke.cmake)
    set_tests_properties(cli.ui_smoke_under_xvfb PROPERTIES
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" RUN_SERIAL TRUE)
  endif()
  # Mesa and VTK keep allocations until exit: not our leaks (ASan builds).
  set_tests_properties(cli.run_tiny_frames cli.render_from_vtk PROPERTIES
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()

# --- Hard cases through the real executable (tests/cases/hard/): each must finish "ok" with no
# lost particle, finite, and a continuity residual below 1e-9 in every diagnostics row; one case
# must blow up and be reported as such (exit code 3, status "blow_up", last good state kept). ---
if(TARGET fluidbed)
  set(hard_dir ${CMAKE_CURRENT_SOURCE_DIR}/cases/hard)
  # (every hard case at every fidelity preset: tools/stress/hard_presets.sh, release build)
  foreach(hard sudden_start fine_cells eps_floor stiff_spring steep_60 horizontal_90 ramp_10)
    set(hard_out ${CMAKE_CURRENT_BINARY_DIR}/hard_${hard})
    set(hard_floor OFF)
    if(hard STREQUAL "eps_floor")
      set(hard_floor ON)
    endif()
    add_test(NAME cli.hard.${hard}
             COMMAND fluidbed run ${hard_dir}/${hard}.toml --out ${hard_out} --no-progress --force)
    add_test(NAME cli.hard.${hard}_outputs
             COMMAND ${CMAKE_COMMAND} -DOUT=${hard_out} -DREQUIRE_FLOOR=${hard_floor}
                     -P ${hard_dir}/check_hard_run.cmake)
    set_tests_properties(cli.hard.${hard} PROPERTIES FIXTURES_SETUP hard_${hard})
    set_tests_properties(cli.hard.${hard}_outputs PROPERTIES FIXTURES_REQUIRED hard_${hard})
  endforeach()

  # The stiffest spring `fluidbed check` accepts at the seed dt (2e-4 s) is 1410 N/m (packed-bed
  # limit); the case uses it, 1411 N/m is refused with the stability limit named.
  add_test(NAME cli.hard.check_accepts_stiff_spring
           COMMAND fluidbed check ${hard_dir}/stiff_spring.toml)
  add_test(NAME cli.hard.check_refuses_stiffer_spring
           COMMAND fluidbed check ${hard_dir}/stiff_spring.toml --set contact.stiffness=1411)
  set_tests_properties(cli.hard.check_refuses_stiffer_spring PROPERTIES
                       PASS_REGULAR_EXPRESSION "above the stability limit")

  # Reliability from the outside: SIGKILL + --resume (after gas-on at 1 and 2 threads, and while
  # settling), SIGINT / SIGTERM, the folder lock, a previous run in the folder, a full disk
  # (ulimit -f), a folder named with quotes and $(...). Each resumed run must end byte-identical
  # to the uninterrupted one (the reference fixture).
  set(reliability_dir ${CMAKE_CURRENT_BINARY_DIR}/reliability)
  set(reliability_sh ${CMAKE_CURRENT_SOURCE_DIR}/cases/reliability/run_tests.sh)
  add_test(NAME cli.reliability.reference
           COMMAND bash -c "rm -rf '${reliability_dir}' && bash '${reliability_sh}' \"$0\" '${reliability_dir}' reference"
                   $<TARGET_FILE:fluidbed>)
  set_tests_properties(cli.reliability.reference PROPERTIES FIXTURES_SETUP reliability_reference
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  foreach(t resume_1 resume_2 resume_settling sigint sigterm lock previous_run disk_full quoting
            foreign_checkpoint study_folder study_sigint refused_starts small_things)
    add_test(NAME cli.reliability.${t}
             COMMAND bash ${reliability_sh} $<TARGET_FILE:fluidbed> ${reliability_dir} ${t})
    set_tests_properties(cli.reliability.${t} PROPERTIES FIXTURES_REQUIRED reliability_reference
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endforeach()

  # Hertz-Mindlin impacts set up as a user would: a particle CSV and --from (docs/model.md 2.7).
  set(hertz_sh ${CMAKE_CURRENT_SOURCE_DIR}/cases/hertz/run_tests.sh)
  foreach(t head_on linear_differs sliding)
    add_test(NAME cli.hertz.${t}
             COMMAND bash ${hertz_sh} $<TARGET_FILE:fluidbed> ${CMAKE_CURRENT_BINARY_DIR}/hertz_${t}
                     ${t})
    set_tests_properties(cli.hertz.${t} PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endforeach()

  add_test(NAME cli.hard.blow_up_is_reported
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:fluidbed> -DCASE=${hard_dir}/blow_up.toml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/hard_blow_up -P ${hard_dir}/run_blow_up.cmake)
endif()
