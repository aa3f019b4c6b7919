// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The accuracy of the methods, like the paper's Table 2: min, mean, max, std, RMSE and p75 of the
// position error at the reference points.
#include <QTableWidget>

#include "headway/pipeline/analysis.hpp"

namespace headway::widgets {

class MetricsTable : public QTableWidget {
 public:
  explicit MetricsTable(QWidget* parent = nullptr);
  void show_analysis(const Analysis& a);
};

}  // namespace headway::widgets
