# headway: the desktop application.
add_library(headway_gui STATIC
  session.cpp session.hpp
  edit_commands.cpp
  main_window.cpp main_window.hpp
  main_window_docks.cpp main_window_menus.cpp main_window_files.cpp main_window_plan.cpp main_window_walks.cpp
  main_window_teaching.cpp
)
set_target_properties(headway_gui PROPERTIES AUTOMOC ON)
target_include_directories(headway_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(headway_gui PRIVATE HEADWAY_LESSONS_DIR="${PROJECT_SOURCE_DIR}/sample_data/lessons")
target_link_libraries(headway_gui PUBLIC headway_widgets Qt6::Widgets Qt6::Concurrent PRIVATE headway_warnings)

add_executable(headway main.cpp ${PROJECT_SOURCE_DIR}/resources/headway.qrc)
set_target_properties(headway PROPERTIES AUTORCC ON)
target_compile_definitions(headway PRIVATE HEADWAY_VERSION="${PROJECT_VERSION}")
target_link_libraries(headway PRIVATE headway_gui headway_warnings)
