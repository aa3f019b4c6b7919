add_executable(headway-cli
  main.cpp
  arguments.cpp
  command_run.cpp
  output_files.cpp
)
target_link_libraries(headway-cli PRIVATE headway_core headway_warnings)
