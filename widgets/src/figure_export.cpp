#include "headway/widgets/figure_export.hpp"

#include <QBuffer>
#include <QDir>
#include <QFileInfo>
#include <QSvgGenerator>
#include <stdexcept>

namespace headway::widgets {

void save_plot(AnalysisPlot& plot, const QString& path, int width_px, int height_px, int dpi) {
  const double scale = std::max(0.25, dpi / 96.0);
  const int w = static_cast<int>(std::lround(width_px / scale)), h = static_cast<int>(std::lround(height_px / scale));
  plot.resize(w, h);
  plot.prepare_for_size(w, h);
  const QString ext = QFileInfo(path).suffix().toLower();
  bool ok = false;
  if (ext == QLatin1String("png")) {
    ok = plot.savePng(path, w, h, scale, -1, dpi);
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
  for (auto& plot : make_all_plots()) {
    plot->show_analysis(a, ctx);
    ExportedFigure f;
    f.name = plot->figure_name();
    for (const QString& format : o.formats) {
      const QString path = QDir(dir).filePath(f.name + QLatin1Char('.') + format);
      save_plot(*plot, path, o.width_px, o.height_px, o.dpi);
      f.files << path;
    }
    // The report embeds a PNG whatever the formats asked for.
    const double scale = std::max(0.25, o.dpi / 96.0);
    const QPixmap pix = plot->toPixmap(static_cast<int>(o.width_px / scale), static_cast<int>(o.height_px / scale), scale);
    QBuffer buffer(&f.png_bytes);
    buffer.open(QIODevice::WriteOnly);
    pix.save(&buffer, "PNG");
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace headway::widgets
