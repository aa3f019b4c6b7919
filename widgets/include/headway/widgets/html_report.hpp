// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One self-contained HTML report: the figures embedded, the metrics tables (like the paper's
// Tables 1 and 2), the parameters used and the warnings of reading.
#include <QString>
#include <vector>

#include "headway/pipeline/analysis.hpp"
#include "headway/widgets/figure_export.hpp"

namespace headway::widgets {

QString html_report(const Analysis& a, const AnalysisOptions& options, const QString& title,
                    const std::vector<ExportedFigure>& figures);

}  // namespace headway::widgets
