// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/method_style.hpp"

namespace headway::widgets {

QColor method_color(Method m) {
  switch (m) {
    case Method::ohd: return {214, 39, 40};
    case Method::ghd: return {31, 119, 180};
    case Method::lhd: return {44, 160, 44};
    case Method::khd: return {227, 89, 173};
    case Method::rkhd: return {255, 127, 14};
    case Method::mpf: return {148, 103, 189};
  }
  return Qt::black;
}

QString method_label(Method m) {
  switch (m) {
    case Method::ohd: return QStringLiteral("OHD (raw heading)");
    case Method::ghd: return QStringLiteral("GHD (map-snapped)");
    case Method::lhd: return QStringLiteral("LHD (least squares)");
    case Method::khd: return QStringLiteral("KHD (Kalman filter)");
    case Method::rkhd: return QStringLiteral("RKHD (robust, Headway's)");
    case Method::mpf: return QStringLiteral("MPF (map-matched, Headway's)");
  }
  return {};
}

}  // namespace headway::widgets
