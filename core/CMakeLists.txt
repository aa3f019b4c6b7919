# headway_core: the library. C++20 + Eigen, no Qt.
add_library(headway_core STATIC
  src/angles.cpp
  src/diagnostics.cpp
  src/text_scan.cpp
  src/record_fields.cpp
  src/csv_table.cpp
  src/orientation_math.cpp
  src/read_ipin.cpp
  src/read_msilc.cpp
  src/read_csv_folders.cpp
  src/read_plain_csv.cpp
  src/read_recording.cpp
  src/signal.cpp
  src/imu_grid.cpp
  src/heading_sources.cpp
  src/step_detection.cpp
  src/pdr.cpp
  src/file_output.cpp
  src/heading_error_model.cpp
  src/heading_kalman.cpp
  src/heading_methods.cpp
  src/metrics.cpp
  src/plan.cpp
  src/plan_frame.cpp
  src/simulator.cpp
  src/analysis.cpp
  src/paper_reproduction.cpp
  src/project.cpp
  src/trajectory_io.cpp
  src/plan_import.cpp
  src/robust_heading.cpp
  src/walker_calibration.cpp
  src/step_explanation.cpp
)
target_include_directories(headway_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(headway_core SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(headway_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json headway_warnings
  PRIVATE ${GeographicLib_LIBRARIES})
