// SPDX-License-Identifier: GPL-3.0-or-later
// The signals plot shows the PDR's signals only: after a corridor edit (the PDR reused) it keeps
// what it drew instead of rebuilding millions of samples on a long log; a new PDR or a new title
// draws it anew. The peaks of steps that walk no distance are drawn apart.
#include <gtest/gtest.h>

#include <algorithm>

#include <QApplication>

#include "headway/io/read_recording.hpp"
#include "headway/simulation/simulator.hpp"
#include "headway/widgets/signals_plot.hpp"

#include "widgets_test_support.hpp"

namespace {

QApplication& app() { return headway::test::widgets_test_app(); }

TEST(SignalsPlot, ACorridorEditKeepsTheSignalsAsDrawn) {
  app();
  const headway::SimResult sim = headway::simulate_walk(headway::scenario_by_name("rectangle-3rd-floor"));
  headway::AnalysisOptions o;
  o.plan = sim.plan;
  const headway::Analysis first = headway::analyse(headway::read_ipin_log(sim.ipin_log, "walk.txt"), o);
  headway::widgets::SignalsPlot plot;
  headway::widgets::PlotContext ctx;
  ctx.title = QStringLiteral("walk.txt");
  plot.show_analysis(first, ctx);
  ASSERT_GT(plot.graphCount(), 3);
  const int points = plot.graph(0)->dataCount();
  const QString name = plot.graph(0)->name();
  auto mark = [&plot] { plot.graph(0)->setName(QStringLiteral("as drawn before")); };
  auto rebuilt = [&plot, name] { return plot.graph(0)->name() == name; };

  o.plan->corridors[0].x1_m += 0.5;  // a corridor edit: the heading methods again, the PDR reused
  const headway::Analysis edited = headway::reanalyse(first, o);
  ASSERT_EQ(edited.pdr_data, first.pdr_data);
  mark();
  plot.show_analysis(edited, ctx);
  EXPECT_FALSE(rebuilt());
  EXPECT_EQ(plot.graph(0)->dataCount(), points);

  ctx.title = QStringLiteral("renamed.txt");  // another title: drawn anew
  plot.show_analysis(edited, ctx);
  EXPECT_TRUE(rebuilt());

  const headway::Analysis anew = headway::analyse(headway::read_ipin_log(sim.ipin_log, "walk.txt"), o);  // a new PDR
  mark();
  plot.show_analysis(anew, ctx);
  EXPECT_TRUE(rebuilt());
  EXPECT_EQ(plot.graph(0)->dataCount(), points);
}

TEST(SignalsPlot, StepsThatAreNoStridesHaveMarkersOfTheirOwn) {
  app();
  const headway::SimResult sim = headway::simulate_walk(headway::scenario_by_name("rectangle-3rd-floor"));
  headway::AnalysisOptions o;
  o.plan = sim.plan;
  o.pdr.min_stride_amplitude_ratio = 0.95;  // among the walk's own strides: some fall below
  const headway::Analysis a = headway::analyse(headway::read_ipin_log(sim.ipin_log, "walk.txt"), o);
  const auto& steps = a.pdr().steps;
  const auto none = std::count_if(steps.begin(), steps.end(), [](const headway::Step& s) { return !s.stride(); });
  ASSERT_GT(none, 0);
  headway::widgets::SignalsPlot plot;
  plot.show_analysis(a, {});
  QCPGraph* strides = nullptr;
  QCPGraph* no_strides = nullptr;
  for (int i = 0; i < plot.graphCount(); ++i) {
    if (plot.graph(i)->name().startsWith(QStringLiteral("peaks"))) strides = plot.graph(i);
    if (plot.graph(i)->name().startsWith(QStringLiteral("no stride"))) no_strides = plot.graph(i);
  }
  ASSERT_TRUE(strides && no_strides);
  EXPECT_EQ(no_strides->dataCount(), none);
  EXPECT_EQ(strides->dataCount() + no_strides->dataCount(), static_cast<int>(steps.size()));
  EXPECT_TRUE(no_strides->name().contains(QString::number(none)));
  o.pdr.min_stride_amplitude_ratio = 0.0;  // every step a stride: no such markers
  o.pdr.min_stride_period_ratio = 0.0;
  headway::widgets::SignalsPlot all;
  all.show_analysis(headway::analyse(headway::read_ipin_log(sim.ipin_log, "walk.txt"), o), {});
  for (int i = 0; i < all.graphCount(); ++i) EXPECT_FALSE(all.graph(i)->name().startsWith(QStringLiteral("no stride")));
}

}  // namespace
