// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One colour per method, the same in every plot, the map, the tables and the exports
// (the paper's Figure 9 colours: OHD red, GHD blue, LHD green, KHD pink).
#include <QColor>
#include <QString>

#include "headway/pipeline/analysis.hpp"

namespace headway::widgets {

QColor method_color(Method m);
QString method_label(Method m);  ///< "OHD (raw)", "GHD (map)", ...
inline const QColor kTruthColor{20, 20, 20};
inline const QColor kRawColor{150, 150, 150};
inline const QColor kCorridorColor{90, 110, 140};

}  // namespace headway::widgets
