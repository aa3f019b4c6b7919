// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Drawing helpers shared by the analysis plots: long series decimated, angle series cut where they
// wrap, curves, pens. Private to headway_widgets.
#include <span>
#include <vector>

#include <qcustomplot.h>

namespace headway::widgets {

QVector<double> qvec(const std::vector<double>& v);

/// A gap (NaN, halfway in x) wherever an angle series jumps by more than half a turn.
void insert_wrap_gaps(const QVector<double>& x, const QVector<double>& y, QVector<double>& xs, QVector<double>& ys);

/// A long, uniformly sampled series of a recording (x = t_s − t0_s) reduced to its min/max envelope
/// in `buckets` buckets (each keeps its extremes in time order), read straight from the series
/// without a copy of it; short series pass whole; NaN gaps are kept. With `wrap_gaps`, an angle
/// series first gets insert_wrap_gaps' gaps.
void decimate_series(std::span<const double> t_s, double t0_s, std::span<const double> y, bool wrap_gaps,
                     QVector<double>& xo, QVector<double>& yo, qsizetype buckets = 4000);

/// A parametric curve (x, y) in the order given.
QCPCurve* add_curve(QCustomPlot* plot, const QVector<double>& x, const QVector<double>& y, const QPen& pen,
                    const QString& name);
/// The same into a curve already made (t: 0, 1, 2, …).
QCPCurve* fill_curve(QCPCurve* c, const QVector<double>& x, const QVector<double>& y, const QPen& pen,
                     const QString& name);

/// Pale dotted grid lines, no sub-grid.
void style_axis_rect(QCPAxisRect* r);

/// The pen for a series of `points` points: 1 px beyond 1500 (Qt's fast cosmetic stroker).
QPen line_pen(const QColor& c, double width, qsizetype points);

/// Step indices to x values of a per-step series.
QVector<double> step_axis(std::size_t n);

}  // namespace headway::widgets
