// SPDX-License-Identifier: GPL-3.0-or-later
#include "set_figures.hpp"

#include <QObject>
#include <algorithm>
#include <set>

#include "headway/widgets/walk_set_plots.hpp"

namespace headway::widgets {
namespace {

// A dataset's name as part of a file name: letters, digits, '-', '_' and '.' kept, anything else '_'.
QString file_stem(const std::string& dataset) {
  QString stem = QString::fromStdString(dataset);
  for (QChar& c : stem) {
    if (!(c.isLetterOrNumber() && c.unicode() < 128) && c != QLatin1Char('-') && c != QLatin1Char('_') && c != QLatin1Char('.')) {
      c = QLatin1Char('_');
    }
  }
  return stem.isEmpty() || stem.startsWith(QLatin1Char('.')) ? QStringLiteral("_") + stem : stem;
}

std::vector<std::size_t> members_of(const std::string& dataset, const std::vector<WalkEntry>& walks) {
  std::vector<std::size_t> members;
  for (std::size_t w = 0; w < walks.size(); ++w) {
    if (walks[w].dataset == dataset) members.push_back(w);
  }
  return members;
}

}  // namespace

std::vector<SetFigureSpec> set_figure_specs(const std::vector<DatasetFigures>& figures, const std::vector<WalkEntry>& walks) {
  using Kind = SetFigureSpec::Kind;
  std::vector<SetFigureSpec> specs;
  std::set<QString> stems;
  for (std::size_t d = 0; d < figures.size(); ++d) {
    if (figures[d].dataset == "all") continue;  // the datasets together: the tables only
    QString stem = file_stem(figures[d].dataset);
    while (stems.count(stem)) stem += QLatin1Char('_');  // two names alike once made safe
    stems.insert(stem);
    const QString name = QString::fromStdString(figures[d].dataset);
    std::set<std::string> groups;
    for (std::size_t w : members_of(figures[d].dataset, walks)) groups.insert(walks[w].group);
    const auto groups_shown = static_cast<int>(std::min(groups.size(), GroupErrorsBoxPlot::kMostGroupsShown));
    specs.push_back({Kind::error_cdf, d, QStringLiteral("cdf_") + stem, QObject::tr("Position error CDF, %1").arg(name)});
    specs.push_back({Kind::sorted_walk_errors, d, QStringLiteral("sorted_walk_errors_") + stem,
                     QObject::tr("The walks' mean errors, sorted, %1").arg(name)});
    specs.push_back({Kind::error_against_length, d, QStringLiteral("error_against_length_") + stem,
                     QObject::tr("Mean error against walk length, %1").arg(name)});
    specs.push_back({Kind::error_growth, d, QStringLiteral("error_growth_") + stem,
                     QObject::tr("Error against distance walked, %1").arg(name)});
    SetFigureSpec by_group{Kind::errors_by_group, d, QStringLiteral("errors_by_group_") + stem,
                           QObject::tr("Mean error per group, %1").arg(name)};
    by_group.width_px = std::max(by_group.width_px, 60 * groups_shown);
    specs.push_back(by_group);
  }
  return specs;
}

std::unique_ptr<QCustomPlot> make_set_figure(const SetFigureSpec& spec, const std::vector<DatasetFigures>& figures,
                                             const std::vector<WalkEntry>& walks, const std::vector<WalkScore>& scores,
                                             const std::vector<Method>& methods) {
  using Kind = SetFigureSpec::Kind;
  const DatasetFigures& d = figures.at(spec.dataset);
  const std::vector<std::size_t> members = members_of(d.dataset, walks);
  switch (spec.kind) {
    case Kind::error_cdf: {
      auto plot = std::make_unique<ErrorCdfPlot>();
      plot->show_figures(d);
      return plot;
    }
    case Kind::sorted_walk_errors: {
      auto plot = std::make_unique<SortedWalkErrorsPlot>();
      plot->show_walks(spec.caption, scores, members, methods);
      return plot;
    }
    case Kind::error_against_length: {
      auto plot = std::make_unique<ErrorAgainstLengthPlot>();
      plot->show_walks(spec.caption, scores, members, methods);
      return plot;
    }
    case Kind::error_growth: {
      auto plot = std::make_unique<ErrorGrowthPlot>();
      plot->show_walks(spec.caption, d, scores, members, methods);
      return plot;
    }
    case Kind::errors_by_group: {
      auto plot = std::make_unique<GroupErrorsBoxPlot>();
      plot->show_walks(spec.caption, walks, scores, members, methods);
      return plot;
    }
  }
  return nullptr;
}

QImage draw_set_figure(const SetFigureSpec& spec, const std::vector<DatasetFigures>& figures,
                       const std::vector<WalkEntry>& walks, const std::vector<WalkScore>& scores,
                       const std::vector<Method>& methods) {
  const std::unique_ptr<QCustomPlot> plot = make_set_figure(spec, figures, walks, scores, methods);
  return plot->toPixmap(spec.width_px, spec.height_px, 1.0).toImage();
}

}  // namespace headway::widgets
