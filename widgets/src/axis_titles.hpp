// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Axis titles that fit. A left axis's title is drawn centred along its axis rect, and a title
// longer than the rect is tall (a plot in a low dock) is cut at the widget's edges: such a title
// is shortened (the details after the first comma, then an ellipsis) and comes back in full when
// there is room again. Private to headway_widgets.
#include <qcustomplot.h>

namespace headway::widgets {

/// Lays the plot out at width × height and fits the title of every axis rect's left axis to it.
void fit_axis_titles(QCustomPlot& plot, int width, int height);

/// "heading (°, clockwise from north)" → "heading (°)"; "diagonal of P (deg²), log scale" →
/// "diagonal of P (deg²)"; a title without ", " comes back as it is.
QString shortened_axis_title(const QString& title);

}  // namespace headway::widgets
