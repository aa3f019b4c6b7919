# SPDX-License-Identifier: GPL-3.0-or-later
# headway_widgets: Qt drawing of what core computes: the plan image, the analysis plots
# (QCustomPlot), their export and the HTML report. The GUI and `headway-cli export` share them.
add_library(headway_widgets STATIC
  src/plan_painter.cpp
  src/method_style.cpp
  src/plot_drawing.cpp
  src/axis_titles.cpp
  src/legend_placement.cpp
  src/analysis_plot.cpp
  src/trajectory_plot.cpp
  src/heading_plot.cpp
  src/kalman_plots.cpp
  src/correction_plot.cpp
  src/position_error_plot.cpp
  src/signals_plot.cpp
  src/analysis_plots.cpp
  src/figure_export.cpp
  src/html_report.cpp
  src/polyline_decimator.cpp
  src/distinct_marks.cpp
  src/decimated_curve.cpp
  src/column_envelope.cpp
  src/decimated_graph.cpp
  src/shaded_windows.cpp
  src/map_view.cpp
  src/map_view_corridors.cpp
  src/map_view_walls.cpp
  src/map_view_live.cpp
  src/qr_code.cpp
  src/particle_replay.cpp
  src/particle_cloud_layer.cpp
  src/walls_layer.cpp
  src/corridor_table.cpp
  src/parameter_panel.cpp
  src/metrics_table.cpp
  src/playback_bar.cpp
  src/step_explanation_html.cpp
  src/pipeline_panel.cpp
  src/walk_set_plots.cpp
  src/set_plot_style.cpp
  src/error_growth_plot.cpp
  src/walk_set_report.cpp
  src/walk_set_table.cpp
  src/walk_set_table_model.cpp
  src/walk_set_background.cpp
  src/set_page_view.cpp
  src/set_figures.cpp
  src/walk_set_panel.cpp
  include/headway/widgets/walk_set_panel.hpp
  include/headway/widgets/analysis_plots.hpp
  include/headway/widgets/map_view.hpp
  include/headway/widgets/corridor_table.hpp
  include/headway/widgets/parameter_panel.hpp
  include/headway/widgets/playback_bar.hpp
  include/headway/widgets/pipeline_panel.hpp
  include/headway/widgets/analysis_plot.hpp
)
set_target_properties(headway_widgets PROPERTIES AUTOMOC ON)
target_include_directories(headway_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(headway_widgets
  PUBLIC headway_core Qt6::Core Qt6::Gui Qt6::Widgets Qt6::PrintSupport Qt6::Svg Qt6::Concurrent QCustomPlotQt6::QCustomPlotQt6
  PRIVATE headway_version headway_warnings PkgConfig::QRENCODE)
