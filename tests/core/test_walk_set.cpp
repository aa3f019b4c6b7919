// SPDX-License-Identifier: GPL-3.0-or-later
// The walk-set evaluation's numerics: the manifest, the group bootstrap, leave-one-group-out
// cross-validation, the CDF and the pooled p75, on small cases whose answer is known.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "headway/base/diagnostics.hpp"
#include "headway/evaluation/duplicate_walks.hpp"
#include "headway/evaluation/set_statistics.hpp"
#include "headway/evaluation/set_summary.hpp"
#include "headway/evaluation/set_tables.hpp"
#include "headway/evaluation/walk_manifest.hpp"
#include "headway/evaluation/walk_set.hpp"
#include "headway/metrics/metrics.hpp"
#include "test_support.hpp"

using namespace headway;

TEST(WalkManifest, QuotesBothListSeparatorsCommentsAndRelativePaths) {
  const std::string text =
      "# a comment line\n"
      "recording,dataset,group,directions_deg,declination_deg,notes,extra\n"
      "walks/a.txt,ds,g1,\"0, 90,180,270\",4,\"with, a comma\",x\n"
      "\n"
      "\"../b.txt\",ds,g2,10 100 190 280,,\"says \"\"hi\"\"\",\n"
      "/abs/c.txt,,,,,,\n";
  const auto w = parse_walk_manifest(text, "/data/set/walks.csv");
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0].recording, "/data/set/walks/a.txt");
  EXPECT_EQ(w[0].line, 3u);
  ASSERT_TRUE(w[0].directions_deg);
  EXPECT_EQ(*w[0].directions_deg, (std::vector<double>{0, 90, 180, 270}));
  EXPECT_EQ(w[0].declination_deg, 4.0);
  EXPECT_EQ(w[0].notes, "with, a comma");
  EXPECT_EQ(w[0].other_columns.at("extra"), "x");
  EXPECT_EQ(w[1].recording, "/data/b.txt");
  EXPECT_EQ(*w[1].directions_deg, (std::vector<double>{10, 100, 190, 280}));
  EXPECT_FALSE(w[1].declination_deg);
  EXPECT_EQ(w[1].notes, "says \"hi\"");
  EXPECT_EQ(w[1].line, 5u);
  EXPECT_EQ(w[2].recording, "/abs/c.txt");
  EXPECT_EQ(w[2].group, "abs");  // no group: the recording's folder
  EXPECT_NE(w[0].name, w[1].name);
}

TEST(WalkManifest, ABadRowNamesItsLine) {
  try {
    parse_walk_manifest("recording,declination_deg\na.txt,4\nb.txt,four\n", "set.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic().line, 3u);
    EXPECT_NE(std::string(e.what()).find("set.csv:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("declination_deg"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_walk_manifest("dataset,group\nx,y\n", "m.csv"), InputError);               // no recording column
  EXPECT_THROW(parse_walk_manifest("recording,dataset\n,x\n", "m.csv"), InputError);            // no recording in a row
  EXPECT_THROW(parse_walk_manifest("recording,directions_deg\na,\"1 2\n", "m.csv"), InputError);  // unterminated quote
  EXPECT_THROW(parse_walk_manifest("recording\na,b\n", "m.csv"), InputError);                   // ragged
  EXPECT_THROW(parse_walk_manifest("recording,directions_deg\na,\"1 x\"\n", "m.csv"), InputError);
  EXPECT_THROW(parse_walk_manifest("", "m.csv"), InputError);
}

TEST(WalkManifest, NamesAreUniqueAndSafe) {
  std::vector<WalkEntry> w(3);
  w[0].recording = "/x/a b.txt";
  w[0].dataset = "d";
  w[1].recording = "/y/a b.txt";
  w[1].dataset = "d";
  w[2].recording = "/z/phyphox-folder";
  name_walks(w);
  EXPECT_EQ(w[0].name, "d_a_b");
  EXPECT_EQ(w[1].name, "d_a_b_2");
  EXPECT_EQ(w[2].name, "phyphox-folder");
}

TEST(SetStatistics, MedianAndCdf) {
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(median({4, 1, 2, 3}), 2.5);
  EXPECT_TRUE(std::isnan(median({})));
  const Cdf c = empirical_cdf({2.0, 1.0, 4.0, 3.0});
  EXPECT_EQ(c.value, (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(c.fraction, (std::vector<double>{0.25, 0.5, 0.75, 1.0}));
}

TEST(SetStatistics, BootstrapOfAConstantDifferenceHasNoWidth) {
  const std::vector<double> v{-0.5, -0.5, -0.5, -0.5};
  const std::vector<std::string> g{"a", "a", "b", "c"};
  const MeanInterval m = bootstrap_group_mean(v, g, 2000, 7);
  EXPECT_DOUBLE_EQ(m.mean, -0.5);
  EXPECT_NEAR(m.low, -0.5, 1e-12);
  EXPECT_NEAR(m.high, -0.5, 1e-12);
}

TEST(SetStatistics, BootstrapResamplesWholeGroupsAndIsSeeded) {
  // Two groups: a at 0 (three walks), b at 1 (one walk). Resampling groups, a mean is 0 (aa),
  // 1 (bb) or 1/4 (ab or ba: 1 of 4 walks): the interval spans [0, 1]; walks resampled alone
  // would almost never reach 1.
  const std::vector<double> v{0, 0, 0, 1};
  const std::vector<std::string> g{"a", "a", "a", "b"};
  const MeanInterval m = bootstrap_group_mean(v, g, 10000, 3);
  EXPECT_DOUBLE_EQ(m.mean, 0.25);
  EXPECT_DOUBLE_EQ(m.low, 0.0);
  EXPECT_DOUBLE_EQ(m.high, 1.0);
  const MeanInterval again = bootstrap_group_mean(v, g, 10000, 3);
  EXPECT_EQ(again.low, m.low);
  EXPECT_EQ(again.high, m.high);
  EXPECT_THROW(bootstrap_group_mean(v, std::vector<std::string>{"a"}, 10, 1), std::invalid_argument);
}

TEST(SetStatistics, BootstrapIntervalOfNoisyDifferencesCoversTheirMean) {
  std::vector<double> v;
  std::vector<std::string> g;
  for (int k = 0; k < 40; ++k) {
    v.push_back(-1.0 + 0.5 * std::sin(1.7 * k));
    g.push_back("g" + std::to_string(k / 2));
  }
  const MeanInterval m = bootstrap_group_mean(v, g);
  EXPECT_LT(m.low, m.mean);
  EXPECT_GT(m.high, m.mean);
  EXPECT_LT(m.high, 0.0);  // clearly below zero
  EXPECT_EQ(m.resamples, 10000u);
}

TEST(SetStatistics, WithFewerThanFiveGroupsTheWalksAreResampledAndOneWalkHasNoInterval) {
  // One group (a floor's every trace): a group bootstrap can only return the mean itself.
  const std::vector<double> v{-0.2, 0.4, -0.6, 0.1, -0.3, 0.0};
  const std::vector<std::string> one(v.size(), "site1/F1");
  EXPECT_FALSE(bootstrap_group_mean(v, one, 2000, 5).informative());  // the zero-width interval it gives
  const MeanInterval m = bootstrap_mean(v, one, 2000, 5);
  EXPECT_TRUE(m.walks_resampled);
  EXPECT_EQ(m.groups, 1u);
  EXPECT_TRUE(m.informative());
  EXPECT_LT(m.low, m.mean);
  EXPECT_GT(m.high, m.mean);
  // Five groups or more: groups are resampled, as before.
  const std::vector<std::string> five{"a", "b", "c", "d", "e", "e"};
  EXPECT_FALSE(bootstrap_mean(v, five, 2000, 5).walks_resampled);
  EXPECT_EQ(bootstrap_mean(v, five, 2000, 5).groups, 5u);
  // A single walk: no interval at all, and the tables say so instead of printing one of zero width.
  EXPECT_FALSE(bootstrap_mean(std::vector<double>{0.7}, std::vector<std::string>{"g"}, 2000, 5).informative());
}

TEST(WalkManifest, AFolderInADatasetsOwnLayoutTakesItsDatasetAndGroupFromIt) {
  const std::vector<std::string> recordings = {
      "/data/ms/site1/B1/path_data_files/5d11.txt", "/data/ms/site1/F2/path_data_files/5d12.txt",
      "/data/ms/site2/B1/path_data_files/5d21.txt", "/data/ipin/IPIN2023_T3_TrainingTrial22_repetition01.txt",
      "/data/ipin/IPIN2023_T3_TestingTrial05.txt", "/data/other/walk_a/walk.txt"};
  const std::vector<WalkEntry> w = walks_in_folder("/data", recordings);
  ASSERT_EQ(w.size(), recordings.size());
  EXPECT_EQ(w[0].dataset, "site1");
  EXPECT_EQ(w[0].group, "site1/B1");
  EXPECT_EQ(w[1].group, "site1/F2");
  EXPECT_EQ(w[2].dataset, "site2");
  EXPECT_EQ(w[2].group, "site2/B1");  // not the same group as site1's B1
  EXPECT_EQ(w[3].dataset, "data");  // one level down: the folder's own name
  EXPECT_EQ(w[3].group, "trial22");
  EXPECT_EQ(w[4].group, "trial05");
  EXPECT_EQ(w[5].dataset, "other");  // no known layout: the first level and the parent folder
  EXPECT_EQ(w[5].group, "walk_a");
}

// A folder named through ".." (a relative path, a build tree's data folder) gives the walks the same
// datasets as the folder's plain name.
TEST(WalkManifest, AFolderNamedThroughDotDotTakesTheSameDatasets) {
  const std::vector<WalkEntry> w =
      walks_in_folder("/checkout/../data", {"/checkout/../data/ipin/IPIN2023_T3_TrainingTrial22_repetition01.txt",
                                            "/checkout/../data/other/walk_a/walk.txt"});
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].dataset, "data");
  EXPECT_EQ(w[1].dataset, "other");
  EXPECT_EQ(w[1].group, "walk_a");
}

TEST(SetStatistics, CrossValidationChoosesOnTheOtherGroups) {
  // Three groups, two candidates. Candidate 0 is better on g1 and g2, candidate 1 on g3.
  // Holding out g3, candidate 0 is chosen (best on g1, g2) and scores g3 badly: the
  // cross-validated figure is worse than the in-sample best's.
  const std::vector<std::string> groups{"g1", "g1", "g2", "g3"};
  const std::vector<std::string> datasets{"d", "d", "d", "d"};
  const std::vector<std::vector<double>> score{{1.0, 1.0, 1.0, 5.0}, {2.0, 2.0, 2.0, 1.0}};
  const CrossValidation cv = leave_one_group_out(score, groups, datasets);
  ASSERT_EQ(cv.folds.size(), 3u);
  EXPECT_EQ(cv.folds[0].group, "g1");
  // Without g1: candidate 0 = (1+5)/2 = 3, candidate 1 = 1.5: candidate 1.
  EXPECT_EQ(cv.folds[0].chosen, 1u);
  EXPECT_EQ(cv.folds[1].chosen, 1u);  // without g2: c0 (1+1+5)/3 = 2.33, c1 (2+2+1)/3 = 1.67
  EXPECT_EQ(cv.folds[2].chosen, 0u);  // without g3: c0 1, c1 2
  EXPECT_EQ(cv.walk_score, (std::vector<double>{2.0, 2.0, 2.0, 5.0}));
  // In sample: c0 = 2, c1 = 1.75: candidate 1.
  EXPECT_EQ(cv.in_sample_best, 1u);
  EXPECT_DOUBLE_EQ(cv.criterion[0], 2.0);
  EXPECT_DOUBLE_EQ(cv.criterion[1], 1.75);
  EXPECT_EQ(cv.in_sample_walk_score, score[1]);
}

TEST(SetStatistics, CrossValidationBalancesDatasets) {
  // Dataset A has three walks that prefer candidate 0 a little; dataset B one walk that prefers
  // candidate 1 a lot. Balanced over datasets, candidate 1 wins although most walks prefer 0.
  const std::vector<std::string> datasets{"A", "A", "A", "B"};
  const std::vector<bool> all(4, true);
  const std::vector<double> c0{1.0, 1.0, 1.0, 4.0}, c1{1.2, 1.2, 1.2, 1.0};
  EXPECT_DOUBLE_EQ(balanced_mean(c0, datasets, all), 2.5);
  EXPECT_DOUBLE_EQ(balanced_mean(c1, datasets, all), 1.1);
  std::vector<double> with_nan = c0;
  with_nan[0] = std::nan("");
  EXPECT_DOUBLE_EQ(balanced_mean(with_nan, datasets, all), 2.5);
  EXPECT_TRUE(std::isnan(balanced_mean(c0, datasets, std::vector<bool>(4, false))));
}

TEST(SetSummary, FiguresPerDatasetAndThePairedComparison) {
  std::vector<WalkEntry> walks(3);
  walks[0].dataset = walks[1].dataset = "A";
  walks[2].dataset = "B";
  walks[0].group = "a1";
  walks[1].group = "a2";
  walks[2].group = "b1";
  for (int w = 0; w < 3; ++w) walks[w].name = "walk" + std::to_string(w);
  std::vector<WalkScore> scores(3);
  auto set = [](WalkScore& s, Method m, std::vector<double> errors) {
    s.ok = true;
    s.has_methods = true;
    s.methods[static_cast<std::size_t>(m)].position_errors_m = errors;
    s.methods[static_cast<std::size_t>(m)].position_m = error_stats(errors);
  };
  for (int w = 0; w < 3; ++w) {
    set(scores[w], Method::ohd, {2.0, 4.0});               // mean 3
    set(scores[w], Method::ghd, {1.0, 1.0 + w});           // means 1, 1.5, 2
    for (Method m : {Method::lhd, Method::khd, Method::rkhd}) set(scores[w], m, {10.0});
  }
  const auto f = summarise_walk_set(walks, scores, {Method::ohd, Method::ghd, Method::rkhd}, Method::ghd, 1000);
  ASSERT_EQ(f.size(), 3u);  // A, B, all
  EXPECT_EQ(f[0].dataset, "A");
  EXPECT_EQ(f[2].dataset, "all");
  const MethodSetFigures& ohd = f[0].methods[0];
  EXPECT_DOUBLE_EQ(ohd.mean_of_means_m, 3.0);
  EXPECT_EQ(ohd.pooled_errors_m.size(), 4u);
  EXPECT_DOUBLE_EQ(ohd.pooled_p75_m, 4.0);  // of {2, 2, 4, 4}: rank 2.25, between 4 and 4
  EXPECT_DOUBLE_EQ(ohd.pooled_p50_m, 3.0);  // rank 1.5, between 2 and 4
  EXPECT_DOUBLE_EQ(ohd.pooled_p90_m, 4.0);
  EXPECT_DOUBLE_EQ(ohd.pooled_p95_m, 4.0);
  EXPECT_FALSE(ohd.median_growth_m_per_100m);  // the walks have no distance walked
  EXPECT_NE(summary_md(f, Method::ghd, "Walk set").find("| method | p50 (CEP) | p75 (EvAAL) | p90 | p95 (CE95) |"),
            std::string::npos);
  EXPECT_EQ(ohd.best_on, 0u);
  EXPECT_DOUBLE_EQ(ohd.minus_baseline_m->mean, 3.0 - 1.25);
  const MethodSetFigures& ghd = f[0].methods[1];
  EXPECT_DOUBLE_EQ(ghd.mean_of_means_m, 1.25);
  EXPECT_EQ(ghd.best_on, 2u);
  EXPECT_FALSE(ghd.minus_baseline_m);
  const MethodSetFigures& rkhd = f[2].methods[2];
  EXPECT_EQ(rkhd.harms, 3u);  // 10 m against OHD's 3 m
  EXPECT_EQ(rkhd.helps, 0u);
  ASSERT_EQ(rkhd.harmed_walks.size(), 3u);
  EXPECT_EQ(rkhd.harmed_walks[2].name, walks[2].name);
  EXPECT_DOUBLE_EQ(rkhd.harmed_walks[2].mean_m, 10.0);
  EXPECT_DOUBLE_EQ(rkhd.harmed_walks[2].ohd_m, 3.0);
  // GHD helps where OHD is worse than it by more than 30 % and 1 m: 3 m against 1 and 1.5 m, not 2 m.
  EXPECT_EQ(f[2].methods[1].helps, 2u);
  EXPECT_EQ(f[2].methods[1].harms, 0u);
  EXPECT_TRUE(f[0].methods[1].harmed_walks.empty());
  EXPECT_EQ(ohd.harms + ohd.helps, 0u);
  // The summary names them once, under their dataset, not again under "all".
  const std::string md = summary_md(f, Method::ghd, "Walk set");
  const std::string rows = "| rkhd | " + walks[0].name + " | 10.00 | 3.00 | +7.00 |\n| rkhd | " + walks[1].name + " | 10.00 | 3.00 | +7.00 |\n";
  EXPECT_NE(md.find(rows), std::string::npos) << md;
  EXPECT_EQ(md.find(rows, md.find(rows) + 1), std::string::npos) << md;
}

namespace {
// A walk scored with these methods' mean errors (one truth point each).
WalkScore scored_walk(std::initializer_list<std::pair<Method, double>> means_m) {
  WalkScore s;
  s.ok = s.has_methods = true;
  for (const auto& [m, mean_m] : means_m) s.methods[static_cast<std::size_t>(m)].position_m = error_stats({mean_m});
  return s;
}
}  // namespace

// The front page's table: a row per dataset, the best mean in bold, the interval of the highlighted
// method; a row whose interval resamples walks (fewer than 5 groups) is marked and explained once.
TEST(SetSummary, TheHeadlineTableMarksAndExplainsAnIntervalOverWalks) {
  std::vector<WalkEntry> walks(4);
  std::vector<WalkScore> scores(4);
  for (std::size_t w = 0; w < walks.size(); ++w) {
    walks[w].dataset = "floor";
    walks[w].group = "g" + std::to_string(w % 2);
    walks[w].name = "walk" + std::to_string(w);
    scores[w] = scored_walk({{Method::ohd, 3.0 + 0.1 * static_cast<double>(w)}, {Method::ghd, 2.0},
                             {Method::rkhd, 1.0 + 0.1 * static_cast<double>(w)}});
  }
  const auto f = summarise_walk_set(walks, scores, {Method::ohd, Method::ghd, Method::rkhd}, Method::ghd, 100);
  const std::string md = headline_md(f, Method::ghd, Method::rkhd);
  EXPECT_NE(md.find("| walks | OHD | GHD | RKHD | RKHD − GHD (95 % CI) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| floor (4) | 3.15 | 2.00 | **1.15** |"), std::string::npos) << md;
  EXPECT_NE(md.find("‡ |"), std::string::npos) << md;
  EXPECT_NE(md.find("\n‡ fewer than 5 groups in the row"), std::string::npos) << md;
}

// 300 walks on which RKHD harms (worse than OHD by 30 % and 1 m): the summary names the 10 furthest above it,
// in that order, and counts the others; no line runs long.
TEST(SetSummary, AListOfHarmedWalksNamesTheTenWorstAndCountsTheRest) {
  std::vector<WalkEntry> walks(300);
  std::vector<WalkScore> scores(300);
  for (std::size_t w = 0; w < walks.size(); ++w) {
    walks[w].dataset = "site";
    walks[w].group = "floor" + std::to_string(w % 7);
    walks[w].name = "site_" + std::string(60, 'n') + std::to_string(w);
    const double rkhd_m = 3.0 + static_cast<double>((w * 37) % 300) / 100.0;  // 3.00 to 5.99, each once
    scores[w] = scored_walk({{Method::ohd, 1.0}, {Method::ghd, 1.2}, {Method::rkhd, rkhd_m}});
  }
  const auto f = summarise_walk_set(walks, scores, {Method::ohd, Method::ghd, Method::rkhd}, Method::ghd, 100);
  ASSERT_EQ(f[0].methods[2].harmed_walks.size(), 300u);
  const std::string md = summary_md(f, Method::ghd, "Walk set");
  std::size_t longest = 0;
  std::istringstream in(md);
  std::vector<std::string> rows;
  for (std::string l; std::getline(in, l);) {
    longest = std::max(longest, l.size());
    if (l.rfind("| rkhd | nnn", 0) == 0) rows.push_back(l);
  }
  EXPECT_EQ(rows.size(), kWorstWalksListed) << md;
  EXPECT_EQ(rows.front(), "| rkhd | " + std::string(60, 'n') + "227 | 5.99 | 1.00 | +4.99 |");  // 227 · 37 mod 300 = 299
  EXPECT_NE(md.find("| rkhd | 290 more in walks.csv"), std::string::npos) << md;
  EXPECT_LE(longest, 2000u);
}

// MPF scored over several seeds: the mean error at each truth point, its statistics from those means.
TEST(MeanOverRuns, AveragesEachTruthPointAndTheHeadingError) {
  auto run = [](std::vector<double> e, double heading) {
    WalkMethodScore s;
    s.ran = true;
    s.position_errors_m = e;
    s.position_m = error_stats(e);
    s.heading_vs_truth_deg = error_stats({heading});
    return s;
  };
  const WalkMethodScore m = mean_over_runs({run({1.0, 2.0, 6.0}, 4.0), run({3.0, 2.0, 2.0}, 8.0)});
  ASSERT_TRUE(m.ran);
  EXPECT_EQ(m.position_errors_m, (std::vector<double>{2.0, 2.0, 4.0}));
  ASSERT_TRUE(m.position_m);
  EXPECT_DOUBLE_EQ(m.position_m->mean, 8.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.position_m->max, 4.0);  // the mean's max, not the larger of the runs' (6)
  ASSERT_TRUE(m.heading_vs_truth_deg);
  EXPECT_DOUBLE_EQ(m.heading_vs_truth_deg->mean, 6.0);
  // One run is itself.
  const WalkMethodScore one = mean_over_runs({run({1.0, 5.0}, 3.0)});
  EXPECT_EQ(one.position_errors_m, (std::vector<double>{1.0, 5.0}));
  EXPECT_DOUBLE_EQ(one.position_m->mean, 3.0);
  // Runs that scored different truth points, or none, cannot be averaged.
  EXPECT_THROW(mean_over_runs({run({1.0, 2.0}, 1.0), run({1.0}, 1.0)}), std::invalid_argument);
  EXPECT_THROW(mean_over_runs({}), std::invalid_argument);
  EXPECT_THROW(mean_over_runs({WalkMethodScore{}}), std::invalid_argument);
}

TEST(RepeatedWalks, ATraceShippedTwiceIsScoredWithTheWalkItRepeatsNamed) {
  const headway::test::TempDir dir;
  const std::string walk = headway::test::read_file(std::string(HEADWAY_SOURCE_DIR) + "/sample_data/rectangle-3rd-floor/walk.txt");
  const std::string a = headway::test::write_file(dir.str() + "/floor/a.txt", walk);
  const std::string b = headway::test::write_file(dir.str() + "/floor/b.txt", walk);        // a copy under another name
  const std::string c = headway::test::write_file(dir.str() + "/floor/c.txt", walk + "\n");  // other bytes
  std::vector<WalkEntry> walks = walks_in_folder(dir.str(), {a, b, c, a});                 // and a listed twice
  name_walks(walks);
  std::vector<std::optional<std::size_t>> repeats = find_repeated_walks(walks);
  ASSERT_EQ(repeats.size(), 4u);
  EXPECT_FALSE(repeats[0]);
  EXPECT_EQ(repeats[1], std::optional<std::size_t>(0));
  EXPECT_FALSE(repeats[2]);
  EXPECT_EQ(repeats[3], std::optional<std::size_t>(0));
  // The same bytes in a row that asks for another analysis are not a repeat.
  walks[1].directions_deg = std::vector<double>{0.0, 90.0};
  EXPECT_FALSE(find_repeated_walks(walks)[1]);
  walks[1].directions_deg.reset();
  // The evaluation scores every row, and says which repeats which.
  walks.pop_back();
  const WalkSetResult r = evaluate_walk_set(walks, {AnalysisOptions{}}, 2);
  EXPECT_TRUE(r.scores[0][0].ok);
  EXPECT_TRUE(r.scores[0][1].ok);
  EXPECT_EQ(r.scores[0][1].repeats, std::optional<std::size_t>(0));
  EXPECT_EQ(r.scores[0][1].steps, r.scores[0][0].steps);
  const std::vector<DatasetFigures> figures = summarise_walk_set(walks, r.scores[0], {Method::ohd}, Method::ohd);
  ASSERT_FALSE(figures.empty());
  EXPECT_EQ(figures[0].repeated, 1u);
  EXPECT_EQ(figures[0].failed, 0u);
}
