// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/metrics_table.hpp"

#include <QHeaderView>

#include "headway/widgets/method_style.hpp"

namespace headway::widgets {

MetricsTable::MetricsTable(QWidget* parent) : QTableWidget(7, static_cast<int>(kMethodCount), parent) {
  QStringList cols;
  for (Method m : kMethods) cols << QString::fromLatin1(to_string(m)).toUpper();
  setHorizontalHeaderLabels(cols);
  setVerticalHeaderLabels({tr("min (m)"), tr("mean (m)"), tr("max (m)"), tr("std (m)"), tr("RMSE (m)"), tr("p75 (m)"),
                          tr("heading vs truth (°)")});
  verticalHeaderItem(6)->setToolTip(tr("Mean |heading error| against the truth's bearing between reference points "
                                       "(away from the corners)"));
  horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  for (int c = 0; c < static_cast<int>(kMethodCount); ++c) horizontalHeaderItem(c)->setForeground(method_color(kMethods[c]));
  // Every row in view without scrolling: however the docks share the height out, the table is
  // never lower than its header and its seven rows.
  setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setMinimumHeight(horizontalHeader()->sizeHint().height() + verticalHeader()->length() + 2 * frameWidth());
}

void MetricsTable::show_analysis(const Analysis& a) {
  for (int c = 0; c < static_cast<int>(kMethodCount); ++c) {
    // MPF's column only where it ran (a plan with walls): elsewhere it would be a column of dashes.
    setColumnHidden(c, kMethods[c] == Method::mpf && !a.has(Method::mpf));
    const auto& e = a.result(kMethods[c]).position_error_m;
    const double v[6] = {e ? e->min : 0, e ? e->mean : 0, e ? e->max : 0, e ? e->std : 0, e ? e->rmse : 0, e ? e->p75 : 0};
    for (int r = 0; r < 6; ++r) {
      auto* item = new QTableWidgetItem(e ? QString::number(v[r], 'f', 2) : QStringLiteral("–"));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      setItem(r, c, item);
    }
    const auto& h = a.result(kMethods[c]).heading_error_vs_truth_deg;
    auto* item = new QTableWidgetItem(h ? QString::number(h->mean, 'f', 2) : QStringLiteral("–"));
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    setItem(6, c, item);
  }
}

}  // namespace headway::widgets
