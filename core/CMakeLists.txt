# SPDX-License-Identifier: GPL-3.0-or-later
# headway_core: the library. C++20 + Eigen, no Qt. One folder per stage of the pipeline, in the
# order of HEADWAY_CORE_STAGES (core/README.md): a stage includes only itself and the stages before it.
set(HEADWAY_CORE_STAGES base io pdr heading plan mapmatching simulation metrics pipeline evaluation teaching live
    CACHE INTERNAL "core stages, earliest first")
add_library(headway_core STATIC
  src/base/angles.cpp
  src/base/diagnostics.cpp
  src/io/text_scan.cpp
  src/io/mapped_file.cpp
  src/io/record_fields.cpp
  src/io/csv_table.cpp
  src/io/orientation_math.cpp
  src/io/read_ipin.cpp
  src/io/read_msilc.cpp
  src/io/read_csv_folders.cpp
  src/io/read_plain_csv.cpp
  src/io/read_recording.cpp
  src/io/find_recordings.cpp
  src/io/file_output.cpp
  src/io/heading_steps_csv.cpp
  src/pdr/signal.cpp
  src/pdr/imu_grid.cpp
  src/pdr/heading_sources.cpp
  src/pdr/step_detection.cpp
  src/pdr/pdr.cpp
  src/pdr/causal_strides.cpp
  src/pdr/step_length.cpp
  src/heading/heading_error_model.cpp
  src/heading/heading_kalman.cpp
  src/heading/heading_methods.cpp
  src/heading/robust_heading.cpp
  src/heading/heading_smoother.cpp
  src/heading/rkhd_forward.cpp
  src/heading/rkhd_realtime.cpp
  src/heading/rkhd_legs.cpp
  src/plan/plan.cpp
  src/plan/plan_frame.cpp
  src/plan/plan_import.cpp
  src/plan/plan_beside.cpp
  src/plan/georeference_cal.cpp
  src/plan/png_rows.cpp
  src/plan/wall_grid.cpp
  src/plan/wall_extraction.cpp
  src/plan/wall_cleaning.cpp
  src/plan/wall_mask.cpp
  src/plan/wall_paint.cpp
  src/mapmatching/wall_index.cpp
  src/mapmatching/grid_walls.cpp
  src/mapmatching/seeded_random.cpp
  src/mapmatching/particle_filter.cpp
  src/mapmatching/particle_filter_move.cpp
  src/mapmatching/particle_filter_recovery.cpp
  src/mapmatching/particle_filter_estimate.cpp
  src/mapmatching/particle_filter_resample.cpp
  src/mapmatching/particle_filter_track.cpp
  src/simulation/simulator.cpp
  src/simulation/scenarios.cpp
  src/metrics/metrics.cpp
  src/metrics/walker_calibration.cpp
  src/pipeline/analysis.cpp
  src/pipeline/mpf_walls.cpp
  src/pipeline/method_registry.cpp
  src/pipeline/parameter_table.cpp
  src/pipeline/parameter_rows_pdr.cpp
  src/pipeline/parameter_rows_rkhd.cpp
  src/pipeline/parameter_rows_mpf.cpp
  src/pipeline/project.cpp
  src/pipeline/trajectory_io.cpp
  src/evaluation/brought_trajectory.cpp
  src/evaluation/paper_reproduction.cpp
  src/evaluation/walk_manifest.cpp
  src/evaluation/set_statistics.cpp
  src/evaluation/walk_set.cpp
  src/evaluation/duplicate_walks.cpp
  src/evaluation/walker_transfer.cpp
  src/evaluation/set_summary.cpp
  src/evaluation/set_tables.cpp
  src/evaluation/set_assumptions.cpp
  src/teaching/step_explanation.cpp
  src/live/live_samples.cpp
  src/live/phyphox_protocol.cpp
  src/live/phyphox_replay.cpp
  src/live/live_recording.cpp
  src/live/causal_pdr.cpp
  src/live/live_analysis.cpp
  src/live/live_snapshot.cpp
)
target_include_directories(headway_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(headway_core SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS})
target_link_libraries(headway_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json headway_warnings
  PRIVATE ${GeographicLib_LIBRARIES} PNG::PNG)
