// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Rendering the analysis plots to files: PNG (raster), PDF and SVG (vector), with the very same
// widgets the GUI shows, on whatever Qt platform is running (offscreen needs no display).
#include <QByteArray>
#include <QString>
#include <QStringList>
#include <vector>

#include "headway/widgets/analysis_plots.hpp"

namespace headway::widgets {

struct ExportOptions {
  QStringList formats{QStringLiteral("png")};  ///< any of png, pdf, svg
  int width_px = 1200, height_px = 800;         ///< of the PNG; PDF and SVG keep the same layout
  int dpi = 96;                                 ///< fonts scale with it; the PNG stays width × height px
};

struct ExportedFigure {
  QString name;          ///< "trajectories", ...
  QStringList files;     ///< written paths
  QByteArray png_bytes;  ///< the PNG, for embedding in a report
};

/// Draws every plot and writes DIR/NAME.FORMAT for each; throws std::runtime_error on a write failure.
std::vector<ExportedFigure> export_figures(const Analysis& a, const PlotContext& ctx, const QString& dir,
                                           const ExportOptions& options);

/// Renders one plot to a file by extension (.png, .pdf, .svg) at the given size.
void save_plot(AnalysisPlot& plot, const QString& path, int width_px, int height_px, int dpi = 96);

}  // namespace headway::widgets
