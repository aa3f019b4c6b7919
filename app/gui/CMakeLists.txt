# SPDX-License-Identifier: GPL-3.0-or-later
# headway: the desktop application.
add_library(headway_gui STATIC
  session.cpp session_walls.cpp session.hpp session_live.cpp
  settings_writer.cpp settings_writer.hpp
  data_paths.cpp data_paths.hpp
  edit_commands.cpp
  main_window.cpp main_window.hpp
  main_window_docks.cpp main_window_menus.cpp main_window_files.cpp main_window_plan.cpp main_window_walls.cpp main_window_walks.cpp
  main_window_teaching.cpp main_window_live.cpp
  live_walk.cpp live_walk.hpp connect_dialog.cpp connect_dialog.hpp
)
set_target_properties(headway_gui PROPERTIES AUTOMOC ON)
target_include_directories(headway_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Data beside the program when installed (bin/../share/headway), else, in the build tree, sample_data/.
# The paths on this one file only, so that the other files compile alike in every checkout (ccache).
set_source_files_properties(data_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "HEADWAY_BUILD_DIR=\"${PROJECT_BINARY_DIR}\";HEADWAY_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}/sample_data\"")
target_link_libraries(headway_gui PUBLIC headway_widgets headway_phone Qt6::Widgets Qt6::Concurrent PRIVATE headway_version headway_warnings)

add_executable(headway main.cpp ${PROJECT_SOURCE_DIR}/resources/headway.qrc)
set_target_properties(headway PROPERTIES AUTORCC ON)
target_link_libraries(headway PRIVATE headway_gui headway_version headway_warnings)
