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
  core/test_heading_sources.cpp
  core/test_heading_methods.cpp
  core/test_metrics.cpp
  core/test_plan.cpp
  core/test_simulator.cpp
  core/test_plan_import.cpp
  core/test_robust_heading.cpp
  core/test_step_explanation.cpp
  core/test_project.cpp
)
headway_test(headway_reader_tests core/test_readers.cpp core/test_bad_input.cpp)
headway_test(headway_real_data_tests core/test_real_recordings.cpp)

headway_test(headway_cli_tests cli/test_cli_run.cpp cli/test_cli_angles.cpp cli/test_sample_data.cpp cli/test_cli_export.cpp)
target_compile_definitions(headway_cli_tests PRIVATE HEADWAY_CLI_PATH="$<TARGET_FILE:headway-cli>")
target_link_libraries(headway_cli_tests PRIVATE Qt6::Gui)
add_dependencies(headway_cli_tests headway-cli)

# GUI tests: QTest on the offscreen platform, one ctest entry per test function.
add_executable(headway_gui_tests gui/test_main_window.cpp)
set_target_properties(headway_gui_tests PROPERTIES AUTOMOC ON)
target_compile_definitions(headway_gui_tests PRIVATE HEADWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(headway_gui_tests PRIVATE headway_gui Qt6::Test headway_warnings)
foreach(fn opens_the_sample_project draws_a_corridor_and_undoes_it one_drag_is_one_undo_step
           deletes_the_selected_corridor a_parameter_change_recomputes_and_undoes saves_and_reopens_the_project
           rejects_a_malformed_recording_with_a_message autosaves_unsaved_changes
           plan_tools_suggest_scale_move_and_turn imports_the_msilc_geojson_floor applies_a_walker_profile
           a_moved_recording_can_be_relocated the_mouse_moves_one_cursor_through_every_plot
           playback_steps_seeks_and_plays_every_view_together playback_keys_work_from_the_window
           the_panel_explains_the_kalman_update_of_a_training_step a_parameter_change_during_playback_changes_what_is_shown
           every_lesson_opens_with_its_text_and_methods rkhd_options_change_rkhd_alone_and_are_saved
           a_walk_without_a_plan_takes_its_own_axes)
  add_test(NAME gui.${fn} COMMAND headway_gui_tests ${fn})
  set_tests_properties(gui.${fn} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)
endforeach()

# core's stages include only themselves and the stages before them (core/README.md).
add_test(NAME core.layering
  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core "-DSTAGES=${HEADWAY_CORE_STAGES}"
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckCoreLayers.cmake)

# Reliability (issue 14): crash safety, odd but legal input, the fuzzers' findings.
add_executable(headway_save_loop support/save_loop.cpp)
target_include_directories(headway_save_loop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(headway_save_loop PRIVATE headway_core headway_warnings)
headway_test(headway_reliability_tests core/test_output_angles.cpp core/test_crash_safety.cpp core/test_odd_input.cpp core/test_fuzz_regressions.cpp)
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
foreach(fn the_autosave_after_a_crash_is_offered_and_restores_the_edit declining_the_autosave_opens_the_saved_project
           a_save_to_a_read_only_folder_says_so_and_keeps_the_edit a_save_to_a_full_disk_says_so_and_keeps_the_edit
           a_malformed_project_plan_or_geojson_leaves_the_window_as_it_was)
  add_test(NAME gui.reliability.${fn} COMMAND headway_gui_reliability_tests ${fn})
  set_tests_properties(gui.reliability.${fn} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
endforeach()
