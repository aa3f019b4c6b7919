# SPDX-License-Identifier: GPL-3.0-or-later
# One small test executable per area. Real-data tests read ../shared/data (HEADWAY_SHARED_DATA_DIR).
add_library(headway_test_support INTERFACE)
target_include_directories(headway_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(headway_test_support INTERFACE
  HEADWAY_SHARED_DATA_DIR="${HEADWAY_SHARED_DATA_DIR}"
  HEADWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(headway_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE headway_core headway_test_support headway_warnings GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

headway_test(headway_numerics_tests
  core/test_angles.cpp
  core/test_text_scan.cpp
  core/test_signal.cpp
  core/test_step_detection.cpp
  core/test_hurried_steps.cpp
  core/test_heading_sources.cpp
  core/test_heading_methods.cpp
  core/test_metrics.cpp
  core/test_plan.cpp
  core/test_simulator.cpp
  core/test_plan_import.cpp
  core/test_plan_beside.cpp
  core/test_robust_heading.cpp
  core/test_rkhd_filter.cpp
  core/test_step_explanation.cpp
  core/test_project.cpp
  core/test_parameter_table.cpp
  core/test_method_registry.cpp
  core/test_walk_set.cpp
  core/test_brought_trajectory.cpp
  core/test_walker_transfer.cpp
  core/test_map_matching.cpp
  core/test_mpf_analysis.cpp
  core/test_wall_grid.cpp
  core/test_mpf_image_walls.cpp
  core/test_wall_paint.cpp
)
headway_test(headway_reader_tests core/test_readers.cpp core/test_bad_input.cpp)
# The map's drawing decimated to the screen: the decimation itself, and the curve drawn with it.
headway_test(headway_widgets_tests widgets/test_polyline_decimator.cpp widgets/test_distinct_marks.cpp
             widgets/test_decimated_curve.cpp widgets/test_column_envelope.cpp widgets/test_decimated_graph.cpp
             widgets/test_shaded_windows.cpp widgets/test_signals_plot_reuse.cpp
             widgets/test_series_envelope.cpp widgets/test_walk_set_report.cpp widgets/test_qr_code.cpp)
target_link_libraries(headway_widgets_tests PRIVATE headway_widgets)
target_include_directories(headway_widgets_tests PRIVATE ${PROJECT_SOURCE_DIR}/widgets/src)
headway_test(headway_real_data_tests core/test_real_recordings.cpp)
# Live from a phone: phyphox's protocol, the replay of a recording, the recording written as it streams,
# and the experiment file (read with Qt Core's XML reader).
headway_test(headway_live_tests core/test_phyphox_protocol.cpp core/test_live_recording.cpp core/test_phyphox_replay.cpp
             core/test_phyphox_experiment.cpp core/test_live_analysis.cpp)
target_link_libraries(headway_live_tests PRIVATE Qt6::Core)

headway_test(headway_cli_tests cli/test_cli_run.cpp cli/test_cli_angles.cpp cli/test_sample_data.cpp cli/test_cli_export.cpp cli/test_cli_evaluate.cpp cli/test_cli_brought.cpp
             cli/test_cli_auto_plan.cpp cli/test_cli_mpf.cpp cli/test_cli_parameters.cpp cli/test_cli_live.cpp)
target_compile_definitions(headway_cli_tests PRIVATE HEADWAY_CLI_PATH="$<TARGET_FILE:headway-cli>")
target_link_libraries(headway_cli_tests PRIVATE Qt6::Gui headway_version)
add_dependencies(headway_cli_tests headway-cli)

# GUI tests: QTest on the offscreen platform, one ctest entry per test function. Each entry runs with a
# home folder of its own (settings, window layout, recent files, the untitled autosave): ctest -j runs them
# side by side, and one test's saved layout or autosave must not reach another. A fixture (gui.fresh_homes,
# at the end) empties and makes them first, so a run starts from no settings at all.
# The homes' paths are short, numbered under /tmp (one folder per build tree): fontconfig leaks what it
# allocates for a long HOME path (LeakSanitizer fails the sanitizer run on it).
string(MD5 build_tree_hash "${CMAKE_CURRENT_BINARY_DIR}")
string(SUBSTRING "${build_tree_hash}" 0 8 build_tree_hash)
set(gui_homes_dir "/tmp/headway-gui-${build_tree_hash}")
function(headway_gui_test_entries exe prefix timeout)
  foreach(fn ${ARGN})
    get_property(homes GLOBAL PROPERTY headway_gui_homes)
    list(LENGTH homes index)
    set(home "${gui_homes_dir}/${index}")
    set_property(GLOBAL APPEND PROPERTY headway_gui_homes "${home}")
    add_test(NAME gui.${prefix}${fn} COMMAND ${exe} ${fn})
    set_tests_properties(gui.${prefix}${fn} PROPERTIES TIMEOUT ${timeout} FIXTURES_REQUIRED gui_homes
      ENVIRONMENT "QT_QPA_PLATFORM=offscreen;HOME=${home};XDG_CONFIG_HOME=${home}/.config;XDG_DATA_HOME=${home}/.local/share;XDG_CACHE_HOME=${home}/.cache")
  endforeach()
endfunction()

add_executable(headway_gui_tests gui/test_main_window.cpp)
set_target_properties(headway_gui_tests PROPERTIES AUTOMOC ON)
target_compile_definitions(headway_gui_tests PRIVATE HEADWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           HEADWAY_SHARED_DATA_DIR="${HEADWAY_SHARED_DATA_DIR}")
target_link_libraries(headway_gui_tests PRIVATE headway_gui Qt6::Test headway_warnings)
headway_gui_test_entries(headway_gui_tests "" 120
  opens_the_sample_project an_opened_file_is_remembered_in_the_recent_files draws_a_corridor_and_undoes_it one_drag_is_one_undo_step
  deletes_the_selected_corridor a_parameter_change_recomputes_and_undoes saves_and_reopens_the_project
  rejects_a_malformed_recording_with_a_message autosaves_unsaved_changes
  plan_tools_suggest_scale_move_and_turn imports_the_msilc_geojson_floor applies_a_walker_profile
  a_moved_recording_can_be_relocated the_mouse_moves_one_cursor_through_every_plot
  playback_steps_seeks_and_plays_every_view_together playback_keys_work_from_the_window
  the_panel_explains_the_kalman_update_of_a_training_step a_parameter_change_during_playback_changes_what_is_shown
  every_lesson_opens_with_its_text_and_methods rkhd_options_change_rkhd_alone_and_are_saved
  a_walk_without_a_plan_takes_its_own_axes the_stride_threshold_and_the_gyro_bias_are_parameters_saved_with_the_project
  rkhds_smoother_is_a_parameter_saved_with_the_project rkhds_pause_options_are_parameters_saved_with_the_project
  the_stride_ramp_is_a_parameter_and_the_panel_explains_a_part_stride
  the_least_stride_period_is_a_parameter_and_the_panel_explains_a_hurried_step
  a_walk_set_evaluates_sorts_and_opens_a_walk the_walk_sets_mpf_is_scored_over_the_seeds_asked_for)

# The main window at 1440×900: axis titles, the metrics table, the map's legend.
add_executable(headway_gui_polish_tests gui/test_window_polish.cpp)
set_target_properties(headway_gui_polish_tests PROPERTIES AUTOMOC ON)
target_compile_definitions(headway_gui_polish_tests PRIVATE HEADWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           HEADWAY_SHARED_DATA_DIR="${HEADWAY_SHARED_DATA_DIR}")
target_link_libraries(headway_gui_polish_tests PRIVATE headway_gui Qt6::Test headway_warnings)
headway_gui_test_entries(headway_gui_polish_tests "" 120
  the_heading_axis_title_fits_inside_the_plot the_metrics_table_shows_every_row_without_scrolling
  the_map_legend_leaves_the_ipin_trajectories_free the_kalman_tabs_show_rkhds_filter_when_chosen
  the_parameter_form_has_room_for_several_rows)

# The parameter panel made from the parameter table: every parameter a row, read back exactly, saved.
add_executable(headway_gui_parameter_tests gui/test_parameter_panel.cpp)
set_target_properties(headway_gui_parameter_tests PROPERTIES AUTOMOC ON)
target_compile_definitions(headway_gui_parameter_tests PRIVATE HEADWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(headway_gui_parameter_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(headway_gui_parameter_tests PRIVATE headway_gui Qt6::Test headway_warnings)
headway_gui_test_entries(headway_gui_parameter_tests "parameters." 120
  every_parameter_has_a_row_that_shows_and_reads_back_its_value the_advanced_rows_are_folded_until_asked_for
  an_edit_of_an_advanced_parameter_is_one_undo_step_and_is_saved)

# Plans found beside recordings, on open (the shared recordings' floor files and .cal).
add_executable(headway_gui_plan_tests gui/test_plan_on_open.cpp)
set_target_properties(headway_gui_plan_tests PROPERTIES AUTOMOC ON)
target_compile_definitions(headway_gui_plan_tests PRIVATE HEADWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           HEADWAY_SHARED_DATA_DIR="${HEADWAY_SHARED_DATA_DIR}")
target_link_libraries(headway_gui_plan_tests PRIVATE headway_gui Qt6::Test headway_warnings)
headway_gui_test_entries(headway_gui_plan_tests "" 120
  a_bench_ms_trace_opens_with_its_floor_plan the_datasets_own_layout_finds_the_floor_above_the_trace
  an_ipin_cal_sets_the_plans_north nothing_beside_a_recording_proposes_the_walks_axes_applied_by_one_click
  opening_a_floor_folder_opens_its_traces_as_a_walk_set_with_the_floor)

# The Walks panel: raised when a set opens, filtered by group, the report's figures, cancelled mid-run.
add_executable(headway_gui_walk_set_tests gui/test_walk_set_gui.cpp)
set_target_properties(headway_gui_walk_set_tests PROPERTIES AUTOMOC ON)
target_compile_definitions(headway_gui_walk_set_tests PRIVATE HEADWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(headway_gui_walk_set_tests PRIVATE headway_gui Qt6::Test headway_warnings)
target_include_directories(headway_gui_walk_set_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
headway_gui_test_entries(headway_gui_walk_set_tests "walk_set." 180
  the_panel_is_raised_for_a_set_asked_for_before_the_window_shows the_table_is_filtered_by_group_with_one_decimals_per_column
  the_set_tab_shows_the_reports_figures_and_tables a_brought_trajectory_is_a_column_and_drawn_on_the_walks_map
  another_set_or_closing_the_window_mid_run_stops_the_evaluation)

# The desktop application on a one-hour log: responsive while loading, progress, Cancel.
add_executable(headway_gui_long_log_tests gui/test_long_log_gui.cpp)
set_target_properties(headway_gui_long_log_tests PROPERTIES AUTOMOC ON)
target_compile_definitions(headway_gui_long_log_tests PRIVATE HEADWAY_SHARED_DATA_DIR="${HEADWAY_SHARED_DATA_DIR}")
target_include_directories(headway_gui_long_log_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(headway_gui_long_log_tests PRIVATE headway_gui Qt6::Test headway_warnings)
headway_gui_test_entries(headway_gui_long_log_tests "long_log." 300
  an_hour_opens_with_progress_and_the_window_responsive a_corridor_edit_on_the_hour_recomputes_within_its_budget
  cancel_stops_the_load_and_leaves_the_window_usable teaching_on_the_hour_draws_the_trails_decimated)

# MPF in the desktop application: its options, the particle cloud and its explanation.
add_executable(headway_gui_mpf_tests gui/test_mpf_gui.cpp)
set_target_properties(headway_gui_mpf_tests PROPERTIES AUTOMOC ON)
target_compile_definitions(headway_gui_mpf_tests PRIVATE HEADWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           HEADWAY_SHARED_DATA_DIR="${HEADWAY_SHARED_DATA_DIR}")
target_include_directories(headway_gui_mpf_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(headway_gui_mpf_tests PRIVATE headway_gui Qt6::Test headway_warnings)
headway_gui_test_entries(headway_gui_mpf_tests "mpf." 180
  the_ms_trace_shows_mpf_on_the_map_and_in_the_metrics the_mpf_particle_count_recomputes_and_undoes
  the_replay_reproduces_the_analysis_step_by_step the_view_zooms_to_the_walk_and_back_to_the_whole_plan teaching_mode_draws_the_particle_cloud_of_the_step
  playback_near_the_end_stays_smooth)

# The walls layer on a real MS floor: painted with the mouse, undone, saved as a mask and reopened.
add_executable(headway_gui_walls_tests gui/test_walls_gui.cpp)
set_target_properties(headway_gui_walls_tests PROPERTIES AUTOMOC ON)
target_compile_definitions(headway_gui_walls_tests PRIVATE HEADWAY_SHARED_DATA_DIR="${HEADWAY_SHARED_DATA_DIR}")
target_link_libraries(headway_gui_walls_tests PRIVATE headway_gui Qt6::Test headway_warnings)
headway_gui_test_entries(headway_gui_walls_tests "walls." 180
  a_wall_painted_across_the_corridor_changes_mpf_and_undo_gives_the_first_track_back
  the_painted_walls_are_saved_as_a_mask_and_reopened)

# Live from a phone in the desktop application: the replay server on 127.0.0.1, the window connected.
add_executable(headway_gui_live_tests gui/test_live_gui.cpp)
set_target_properties(headway_gui_live_tests PROPERTIES AUTOMOC ON)
target_compile_definitions(headway_gui_live_tests PRIVATE HEADWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           HEADWAY_SHARED_DATA_DIR="${HEADWAY_SHARED_DATA_DIR}")
target_link_libraries(headway_gui_live_tests PRIVATE headway_gui Qt6::Test headway_warnings)
headway_gui_test_entries(headway_gui_live_tests "live." 180
  a_replayed_walk_is_drawn_live_and_its_recording_reopens_the_same the_experiment_is_served_for_the_phone_to_load)

# core's stages include only themselves and the stages before them (core/README.md).
add_test(NAME core.layering
  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core "-DSTAGES=${HEADWAY_CORE_STAGES}"
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckCoreLayers.cmake)

# Install and package: the version, the data folders, the man pages, the bash completion.
headway_test(headway_install_tests install/test_version.cpp install/test_data_paths.cpp install/test_completion.cpp)
target_compile_definitions(headway_install_tests PRIVATE
  HEADWAY_CLI_PATH="$<TARGET_FILE:headway-cli>" HEADWAY_GUI_PATH="$<TARGET_FILE:headway>"
  HEADWAY_PROJECT_VERSION="${PROJECT_VERSION}" HEADWAY_BUILD_DIR="${PROJECT_BINARY_DIR}"
  HEADWAY_COMPLETION_PATH="${PROJECT_SOURCE_DIR}/resources/headway-cli.bash-completion")
target_link_libraries(headway_install_tests PRIVATE headway_gui headway_version nlohmann_json::nlohmann_json)
add_dependencies(headway_install_tests headway-cli headway)

foreach(page headway headway-cli)
  add_test(NAME install.man_page.${page}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${page}> -DNAME=${page} -DVERSION=${PROJECT_VERSION}
            -DOUT=${PROJECT_SOURCE_DIR}/docs/man/${page}.1 -DCHECK=ON -P ${PROJECT_SOURCE_DIR}/cmake/ManPage.cmake)
  set_tests_properties(install.man_page.${page} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endforeach()

# scripts/setup installs every program the tests call (a fresh machine has only what it installs).
add_test(NAME install.setup_provides_programs
  COMMAND ${PROJECT_SOURCE_DIR}/tests/install/check_setup_programs.sh ${PROJECT_SOURCE_DIR})

# The licence (GPL-3.0-or-later, as QCustomPlot's GPL-3.0 requires): LICENSE and an SPDX line in every source file.
add_test(NAME install.source_files_name_their_licence
  COMMAND ${PROJECT_SOURCE_DIR}/tests/install/check_spdx.sh ${PROJECT_SOURCE_DIR})

# The Debian package: made by CPack from this build tree (no second build), unpacked with dpkg -x
# once by the fixture install.package_setup, then every package test runs the programs from there.
# The package is a release artefact: not made from a sanitizer build.
if(NOT HEADWAY_SANITIZE)
  set(package_test_dir "${PROJECT_BINARY_DIR}/package-test")
  add_test(NAME install.package_setup
    COMMAND ${PROJECT_SOURCE_DIR}/tests/install/make_package_root.sh ${CMAKE_CPACK_COMMAND} ${PROJECT_BINARY_DIR}
            ${package_test_dir})
  set_tests_properties(install.package_setup PROPERTIES FIXTURES_SETUP debian_package TIMEOUT 300)
  add_test(NAME install.package_cleanup COMMAND ${CMAKE_COMMAND} -E rm -rf ${package_test_dir})
  set_tests_properties(install.package_cleanup PROPERTIES FIXTURES_CLEANUP debian_package)
  add_executable(headway_package_tests install/test_package.cpp)
  target_compile_definitions(headway_package_tests PRIVATE HEADWAY_PACKAGE_TEST_DIR="${package_test_dir}")
  target_link_libraries(headway_package_tests PRIVATE headway_test_support headway_version headway_warnings
                        nlohmann_json::nlohmann_json GTest::gtest_main)
  gtest_discover_tests(headway_package_tests TEST_PREFIX install. DISCOVERY_TIMEOUT 60
                       PROPERTIES FIXTURES_REQUIRED debian_package ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)
endif()
# Reliability: crash safety, odd but legal input, the fuzzers' findings.
add_executable(headway_save_loop support/save_loop.cpp)
target_include_directories(headway_save_loop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(headway_save_loop PRIVATE headway_core headway_warnings)
headway_test(headway_reliability_tests core/test_output_angles.cpp core/test_crash_safety.cpp core/test_odd_input.cpp core/test_odd_clocks.cpp core/test_fuzz_regressions.cpp)
target_compile_definitions(headway_reliability_tests PRIVATE HEADWAY_SAVE_LOOP_PATH="$<TARGET_FILE:headway_save_loop>")
add_dependencies(headway_reliability_tests headway_save_loop)
target_include_directories(headway_reliability_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)

# The GUI's crash and malformed-input tests, with the helper that crashes after an edit.
add_executable(headway_gui_crash_helper gui/gui_crash_helper.cpp)
target_link_libraries(headway_gui_crash_helper PRIVATE headway_gui Qt6::Test headway_warnings)
add_executable(headway_gui_reliability_tests gui/test_reliability_gui.cpp)
set_target_properties(headway_gui_reliability_tests PROPERTIES AUTOMOC ON)
target_compile_definitions(headway_gui_reliability_tests PRIVATE HEADWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           HEADWAY_GUI_CRASH_HELPER="$<TARGET_FILE:headway_gui_crash_helper>")
target_include_directories(headway_gui_reliability_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(headway_gui_reliability_tests PRIVATE headway_gui Qt6::Test headway_warnings)
add_dependencies(headway_gui_reliability_tests headway_gui_crash_helper)
headway_gui_test_entries(headway_gui_reliability_tests "reliability." 300
  the_autosave_after_a_crash_is_offered_and_restores_the_edit declining_the_autosave_opens_the_saved_project
  a_save_to_a_read_only_folder_says_so_and_keeps_the_edit a_save_to_a_full_disk_says_so_and_keeps_the_edit
  an_autosave_on_a_full_disk_says_so_and_keeps_the_edit a_malformed_project_plan_or_geojson_leaves_the_window_as_it_was)

# The GUI tests' homes (headway_gui_test_entries above), emptied and made again first.
get_property(gui_homes GLOBAL PROPERTY headway_gui_homes)
add_test(NAME gui.fresh_homes COMMAND ${CMAKE_COMMAND} -DROOT=${gui_homes_dir} "-DHOMES=${gui_homes}"
         -P ${PROJECT_SOURCE_DIR}/cmake/FreshTestHomes.cmake)
set_tests_properties(gui.fresh_homes PROPERTIES FIXTURES_SETUP gui_homes)
