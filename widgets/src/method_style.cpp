// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/method_style.hpp"

#include "headway/pipeline/method_registry.hpp"

namespace headway::widgets {

QColor method_color(Method m) { return QColor::fromRgb(method_info(m).rgb); }

QString method_label(Method m) { return QString::fromUtf8(method_info(m).label.data(), static_cast<qsizetype>(method_info(m).label.size())); }

}  // namespace headway::widgets
