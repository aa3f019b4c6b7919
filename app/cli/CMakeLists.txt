# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(headway-cli
  main.cpp
  arguments.cpp
  command_run.cpp
  command_headings.cpp
  command_simulate.cpp
  command_reproduce.cpp
  command_plan_image.cpp
  command_export.cpp
  command_batch.cpp
  command_new_project.cpp
  command_calibrate.cpp
  command_evaluate.cpp
  command_serve_phone.cpp
  command_live.cpp
  evaluate_request.cpp
  evaluate_partial.cpp
  evaluate_sweep.cpp
  floor_image.cpp
  huge_pages.cpp
  method_options.cpp
  output_files.cpp
  parameter_flags.cpp
  run_request.cpp
  run_outputs.cpp
)
target_link_libraries(headway-cli PRIVATE headway_core headway_widgets headway_version headway_warnings headway_phone)
