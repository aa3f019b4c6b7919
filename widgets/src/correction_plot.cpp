// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/correction_plot.hpp"

#include <algorithm>
#include <cmath>

#include "headway/widgets/method_style.hpp"
#include "plot_drawing.hpp"

namespace headway::widgets {

void CorrectionPlot::show_analysis(const Analysis& a, const PlotContext& ctx) {
  reset(ctx.title + QStringLiteral(": heading corrections δ"));
  step_axis_ = true;
  set_axis_titles(QStringLiteral("step"), QStringLiteral("correction δ (°)"));
  if (!a.methods) return;
  for (Method m : {Method::lhd, Method::khd, Method::rkhd}) {
    if (!ctx.visible_method(m)) continue;
    const auto& d = m == Method::lhd ? a.methods->lhd_delta_deg
                    : m == Method::khd ? a.methods->khd_delta_deg
                                       : a.robust->delta_deg;
    QVector<double> x, y;
    for (std::size_t i = 0; i < d.size(); ++i) {
      x.push_back(static_cast<double>(i));
      y.push_back(d[i] ? *d[i] : std::nan(""));
    }
    QCPGraph* g = addGraph();
    g->setData(x, y, true);
    g->setPen(line_pen(method_color(m), 1.3, x.size()));
    if (x.size() <= 1500) g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 3));
    g->setName(method_label(m));
  }
  rescaleAxes();
  xAxis->setRange(-1.0, std::max<double>(1.0, static_cast<double>(a.pdr().steps.size())));
  if (yAxis->range().size() < 2.0) yAxis->setRange(yAxis->range().center(), 2.0);
}

}  // namespace headway::widgets
