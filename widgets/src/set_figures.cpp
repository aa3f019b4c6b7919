// SPDX-License-Identifier: GPL-3.0-or-later
#include "set_figures.hpp"

#include <QObject>

#include "headway/widgets/walk_set_plots.hpp"

namespace headway::widgets {
namespace {
constexpr int kWidthPx = 640, kHeightPx = 440;  // walk_set_figures' size
}

std::vector<SetFigureSpec> set_figure_specs(const std::vector<DatasetFigures>& figures) {
  std::vector<SetFigureSpec> specs;
  for (std::size_t d = 0; d < figures.size(); ++d) {
    if (figures[d].dataset == "all") continue;  // the datasets together: the tables only, as in the report
    const QString name = QString::fromStdString(figures[d].dataset);
    specs.push_back({SetFigureSpec::Kind::error_cdf, d, QStringLiteral("cdf_") + name});
    specs.push_back({SetFigureSpec::Kind::walk_errors, d, QStringLiteral("walk_errors_") + name});
  }
  return specs;
}

// Drawn straight into an image: no PNG between the plot and the page.
QImage draw_set_figure(const SetFigureSpec& spec, const std::vector<DatasetFigures>& figures,
                       const std::vector<WalkEntry>& walks, const std::vector<WalkScore>& scores,
                       const std::vector<Method>& methods) {
  const DatasetFigures& d = figures.at(spec.dataset);
  if (spec.kind == SetFigureSpec::Kind::error_cdf) {
    ErrorCdfPlot cdf;
    cdf.show_figures(d);
    return cdf.toPixmap(kWidthPx, kHeightPx, 1.0).toImage();
  }
  std::vector<std::size_t> members;
  for (std::size_t w = 0; w < walks.size(); ++w) {
    if (walks[w].dataset == d.dataset) members.push_back(w);
  }
  WalkErrorsPlot per_walk;
  per_walk.show_walks(QObject::tr("Mean position error per walk, %1").arg(QString::fromStdString(d.dataset)), walks, scores,
                      members, methods);
  return per_walk.toPixmap(kWidthPx, kHeightPx, 1.0).toImage();
}

}  // namespace headway::widgets
