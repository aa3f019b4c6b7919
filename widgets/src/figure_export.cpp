// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/figure_export.hpp"

#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <cmath>
#include <QSvgGenerator>
#include <stdexcept>

#include "axis_titles.hpp"

namespace headway::widgets {

namespace {
// The PNG of a plot at its final size, with the resolution recorded.
QByteArray render_png(AnalysisPlot& plot, int w, int h, double scale, int dpi) {
  QImage img = plot.toPixmap(w, h, scale).toImage();
  const int dots_per_metre = static_cast<int>(std::lround(dpi / 0.0254));
  img.setDotsPerMeterX(dots_per_metre);
  img.setDotsPerMeterY(dots_per_metre);
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  img.save(&buffer, "PNG");
  return bytes;
}
}  // namespace

void save_plot(AnalysisPlot& plot, const QString& path, int width_px, int height_px, int dpi) {
  const double scale = std::max(0.25, dpi / 96.0);
  const int w = static_cast<int>(std::lround(width_px / scale)), h = static_cast<int>(std::lround(height_px / scale));
  plot.resize(w, h);
  fit_axis_titles(plot, w, h);
  plot.prepare_for_size(w, h);
  const QString ext = QFileInfo(path).suffix().toLower();
  bool ok = false;
  if (ext == QLatin1String("png")) {
    QFile f(path);
    ok = f.open(QIODevice::WriteOnly) && f.write(render_png(plot, w, h, scale, dpi)) >= 0 && f.flush();
  } else if (ext == QLatin1String("pdf")) {
    ok = plot.savePdf(path, w, h, QCP::epNoCosmetic, QStringLiteral("Headway"), plot.figure_name());
  } else if (ext == QLatin1String("svg")) {
    QSvgGenerator svg;
    svg.setFileName(path);
    svg.setSize(QSize(w, h));
    svg.setViewBox(QRect(0, 0, w, h));
    svg.setTitle(plot.figure_name());
    svg.setDescription(QStringLiteral("Headway figure"));
    QCPPainter painter;
    ok = painter.begin(&svg);
    if (ok) {
      plot.toPainter(&painter, w, h);
      ok = painter.end();
    }
  } else {
    throw std::runtime_error("unknown figure format '" + ext.toStdString() + "' (png, pdf or svg)");
  }
  if (!ok) throw std::runtime_error(path.toStdString() + ": cannot write the figure");
}

std::vector<ExportedFigure> export_figures(const Analysis& a, const PlotContext& ctx, const QString& dir,
                                           const ExportOptions& o) {
  QDir().mkpath(dir);
  std::vector<ExportedFigure> out;
  for (auto& plot : make_figure_plots()) {
    // RKHD's filter figures only where it ran as the single filter.
    if (auto* k = dynamic_cast<KalmanPlot*>(plot.get());
        k && k->source() == KalmanFilterSource::rkhd && !(a.robust && !a.robust->state_deg.empty())) {
      continue;
    }
    plot->show_analysis(a, ctx);
    ExportedFigure f;
    f.name = plot->figure_name();
    // The PNG is rendered once: for its file and for the report, which embeds it whatever the formats.
    const double scale = std::max(0.25, o.dpi / 96.0);
    const int w = static_cast<int>(std::lround(o.width_px / scale)), h = static_cast<int>(std::lround(o.height_px / scale));
    plot->resize(w, h);
    fit_axis_titles(*plot, w, h);
    plot->prepare_for_size(w, h);
    f.png_bytes = render_png(*plot, w, h, scale, o.dpi);
    for (const QString& format : o.formats) {
      const QString path = QDir(dir).filePath(f.name + QLatin1Char('.') + format);
      if (format == QLatin1String("png")) {
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly) || file.write(f.png_bytes) != f.png_bytes.size()) {
          throw std::runtime_error(path.toStdString() + ": cannot write the figure");
        }
      } else {
        save_plot(*plot, path, o.width_px, o.height_px, o.dpi);
      }
      f.files << path;
    }
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace headway::widgets
