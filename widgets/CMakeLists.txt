# headway_widgets: Qt drawing of what core computes (plan images now; the plots and the map later).
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui)
add_library(headway_widgets STATIC
  src/plan_painter.cpp
)
target_include_directories(headway_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(headway_widgets PUBLIC headway_core Qt6::Core Qt6::Gui PRIVATE headway_warnings)
