# End-to-end tests of the `thicket` command, as a user runs it. The checks read the HDF5
# output with Debian's python3-h5py (/usr/bin/python3, installed by scripts/ensure_dependencies.sh).
set(THICKET_PYTHON /usr/bin/python3)
# One ctest case per function of a test script: cli.<prefix><case>, run as
# `SCRIPT CASE --thicket BIN --source DIR --workdir DIR` (tests/cli/case_runner.py), label cli.
function(thicket_add_cli_cases script prefix)
  cmake_parse_arguments(arg "" "" "CASES;PROPERTIES" ${ARGN})
  foreach(case IN LISTS arg_CASES)
    add_test(NAME cli.${prefix}${case}
             COMMAND ${THICKET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${case}
                     --thicket $<TARGET_FILE:thicket> --source ${PROJECT_SOURCE_DIR}
                     --workdir ${CMAKE_CURRENT_BINARY_DIR}/work/${prefix}${case})
    set_tests_properties(cli.${prefix}${case} PROPERTIES LABELS cli TIMEOUT 300 ${arg_PROPERTIES})
  endforeach()
endfunction()

set(cli_cases
  quickstart_scene_runs
  summary_has_run_figures_and_means
  bad_input_is_reported_before_any_work
  overrides_are_validated_like_the_file
  existing_output_is_not_overwritten
  a_refused_overwrite_leaves_a_running_file_alone
  no_command_writes_over_its_inputs_or_an_unasked_file
  a_run_that_would_do_nothing_is_refused
  no_library_text_reaches_the_user
  observers_do_not_change_the_trajectory
  same_seed_same_result
  sigkill_leaves_a_readable_file
  restart_from_final_state
  blow_up_stops_with_a_message
  config_reference_is_up_to_date
  list_explains_every_key
  graph_command_exports_and_analyses
  auto_stiffness_settles_before_the_averages_and_is_reported
  a_rule_off_target_at_its_bound_stops_the_run_with_its_reason
  compression_reaches_the_volume_fraction_before_the_averages
  version_and_help)
thicket_add_cli_cases(cli_tests.py "" CASES ${cli_cases})

# Stopping, checkpoints, --resume and write failures (tests/cli/continuation_tests.py).
thicket_add_cli_cases(continuation_tests.py "" CASES a_resumed_run_is_bitwise_the_uninterrupted_one
                      a_resumed_run_with_the_stiffness_rule_is_bitwise
                      a_resumed_multiple_timestep_run_is_bitwise
                      a_resumed_implicit_squeeze_run_is_bitwise
                      each_stop_signal_ends_the_run_as_interrupted resume_refuses_what_it_cannot_continue
                      a_full_disk_fails_the_run_and_never_crashes
                      a_bad_restart_state_is_refused_at_particles_from)

# The out-of-tree plugin workflow: install, build observers/examples against the install,
# run a scene that loads it (tests/cli/plugin_out_of_tree.sh). It installs the current build,
# so it needs `cmake --build` to have finished (ctest runs after the build).
add_test(NAME cli.plugin_out_of_tree
         COMMAND ${CMAKE_COMMAND} -E env CMAKE=${CMAKE_COMMAND} CMAKE_GENERATOR=${CMAKE_GENERATOR}
                 CXX=${CMAKE_CXX_COMPILER}
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin_out_of_tree.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.plugin_out_of_tree PROPERTIES LABELS cli TIMEOUT 600)

# Internal consistency of the observers on a short dense frictional run
# (tests/cli/observer_consistency.py). A case whose observer is not built in exits 77: skipped.
thicket_add_cli_cases(observer_consistency.py "observers." CASES rheology_and_coordination_agree
                      force_distribution_is_normalised huge_friction_mobilizes_nothing
                      PROPERTIES SKIP_RETURN_CODE 77)

# `thicket sweep` (tests/cli/sweep_tests.py): grid, resume, a killed point redone, a bad point
# refused before any work, and the points split over `mpirun -np 2` (openmpi-bin from Debian).
thicket_add_cli_cases(sweep_tests.py "" CASES sweep_runs_resumes_and_redoes_half_written
                      sweep_killed_mid_point_is_resumed a_stopped_sweep_stops_its_points_and_continues_them
                      two_sweeps_on_one_folder_never_run_a_point_twice sweep_with_a_bad_point_runs_nothing
                      sweep_under_mpirun_splits_the_points sweep_check_validates_without_running
                      sweep_point_the_physics_refuses_is_failed_with_its_message
                      a_point_its_scene_stops_is_final_and_not_a_failure)

# scripts/plot.py on real outputs: the PNGs it announces exist, missing data is skipped with a message.
thicket_add_cli_cases(plot_tests.py "plot." CASES plots_every_figure_of_a_full_run
                      skips_what_the_file_does_not_have)

# scripts/paper_figures.py on a tiny real sweep (tests/cli/paper_figures_tests.py): every figure
# and table is written, and the tables hold what the points' summaries say.
thicket_add_cli_cases(paper_figures_tests.py "paper_figures." CASES
                      draws_every_figure_and_tables_of_what_the_points_measured
                      exported_data_redraws_the_same_tables
                      a_point_its_rule_stopped_is_named_among_those_left_out
                      same_points_as_keeps_only_the_points_another_index_repeats
                      refuses_what_is_not_a_sweep_index)

# The committed results of the long studies and sweeps are what their committed data makes
# (tests/cli/committed_results_tests.py): the tables are redrawn from the data alone and compared.
thicket_add_cli_cases(committed_results_tests.py "committed_results." CASES
                      hard_sphere_study_tables_are_what_its_data_makes
                      multiple_timestep_tables_are_what_their_data_makes
                      reproduction_tables_are_what_its_data_makes low_stokes_tables_are_what_their_data_makes
                      finite_size_tables_are_what_their_data_makes
                      sweep_cost_tables_are_what_their_data_makes)
