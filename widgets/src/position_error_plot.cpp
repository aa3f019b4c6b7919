// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/position_error_plot.hpp"

#include "headway/widgets/method_style.hpp"
#include "plot_drawing.hpp"

namespace headway::widgets {

void PositionErrorPlot::show_analysis(const Analysis& a, const PlotContext& ctx) {
  reset(ctx.title + QStringLiteral(": position error at the reference points"));
  set_axis_titles(QStringLiteral("time since the start (s)"), QStringLiteral("position error (m)"));
  if (!a.methods || a.recording().truth.empty()) return;
  QVector<double> t;
  for (const TruthPoint& p : a.recording().truth) {
    if (p.t_s >= a.pdr().start_time_s) t.push_back(p.t_s - a.pdr().start_time_s);
  }
  for (const Step& st : a.pdr().steps) step_times_.push_back(st.t_s - a.pdr().start_time_s);
  for (Method m : kMethods) {
    if (!a.has(m) || !ctx.visible_method(m)) continue;
    const auto& e = a.result(m).position_errors_m;
    QCPGraph* g = addGraph();
    g->setData(t.mid(0, static_cast<qsizetype>(e.size())), qvec(e), true);
    g->setPen(QPen(method_color(m), 1.6));
    g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 5));
    g->setName(method_label(m));
  }
  rescaleAxes();
  yAxis->setRangeLower(0.0);
  axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
}

}  // namespace headway::widgets
