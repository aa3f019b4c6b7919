// SPDX-License-Identifier: GPL-3.0-or-later
#include "axis_titles.hpp"

#include <QFontMetricsF>

namespace headway::widgets {
namespace {
// The title as the plot set it, and as it is shown, kept on the axis itself.
constexpr const char* kFullTitle = "headway_full_title";
constexpr const char* kShownTitle = "headway_shown_title";
}  // namespace

QString shortened_axis_title(const QString& title) {
  const qsizetype comma = title.indexOf(QStringLiteral(", "));
  if (comma < 0) return title;
  const qsizetype open = title.lastIndexOf(QLatin1Char('('), comma);
  const qsizetype close = open < 0 ? -1 : title.indexOf(QLatin1Char(')'), open);
  if (close > comma) return title.left(comma) + title.mid(close);  // the comma is inside a parenthesis
  return title.left(comma);
}

void fit_axis_titles(QCustomPlot& plot, int width, int height) {
  if (width <= 0 || height <= 0) return;
  plot.setViewport(QRect(0, 0, width, height));
  plot.plotLayout()->setOuterRect(QRect(0, 0, width, height));
  plot.plotLayout()->update(QCPLayoutElement::upPreparation);
  plot.plotLayout()->update(QCPLayoutElement::upMargins);
  plot.plotLayout()->update(QCPLayoutElement::upLayout);
  for (QCPAxisRect* r : plot.axisRects()) {
    QCPAxis* axis = r->axis(QCPAxis::atLeft);
    if (!axis) continue;
    QString full = axis->label();
    if (axis->property(kFullTitle).isValid() && axis->property(kShownTitle).toString() == full) {
      full = axis->property(kFullTitle).toString();  // shown shortened: the plot has not set it anew
    }
    const QFontMetricsF metrics(axis->labelFont());
    const double room = r->rect().height();
    QString shown = full;
    if (metrics.horizontalAdvance(shown) > room) shown = shortened_axis_title(full);
    if (metrics.horizontalAdvance(shown) > room) shown = metrics.elidedText(shown, Qt::ElideRight, room);
    axis->setProperty(kFullTitle, full);
    axis->setProperty(kShownTitle, shown);
    if (axis->label() != shown) axis->setLabel(shown);
  }
}

}  // namespace headway::widgets
