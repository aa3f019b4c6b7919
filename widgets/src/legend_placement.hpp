// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Where a map's legend goes: off the trajectories. Private to headway_widgets.
#include <qcustomplot.h>

namespace headway::widgets {

/// Moves the legend of the plot's axis rect to the first corner (top left, top right, bottom left,
/// bottom right) where it covers none of the trajectories (every curve but the plan's outlines and
/// corridors), else to the corner where it covers the fewest of their points.
void place_legend_off_the_data(QCustomPlot& plot);

/// When no corner is free, zooms out (metres stay square) and moves the trajectories to one side,
/// just enough for the legend to fit beside or above them.
void make_room_for_legend(QCustomPlot& plot);

}  // namespace headway::widgets
