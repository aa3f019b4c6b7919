// The signals plot shows the PDR's signals only: after a corridor edit (the PDR reused) it keeps
// what it drew instead of rebuilding millions of samples on a long log; a new PDR or a new title
// draws it anew.
#include <gtest/gtest.h>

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

}  // namespace
