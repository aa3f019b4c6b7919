// SPDX-License-Identifier: GPL-3.0-or-later
// The walk-set report at the scale of a dataset: 420 synthetic walks in three datasets (one of 40
// groups, more than the box plot shows) with long names. Its figures are files beside it, loaded
// lazily, never embedded; no line of report.html or summary.md is longer than 2,000 characters;
// every list of walks stops at the 10 worst per method and says how many more; the walks' table
// has a row per walk linked to its outputs, and the script that sorts and filters it.
#include <gtest/gtest.h>

#include <QImage>
#include <QRegularExpression>
#include <QUrl>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "headway/evaluation/set_tables.hpp"
#include "headway/metrics/metrics.hpp"
#include "headway/widgets/walk_set_report.hpp"
#include "test_support.hpp"
#include "widgets_test_support.hpp"

namespace {
using namespace headway;
using headway::test::read_file;
using headway::test::TempDir;

constexpr std::size_t kLongestLine = 2000;
const std::vector<Method> kAllMethods(std::begin(kMethods), std::end(kMethods));

struct SyntheticSet {
  std::vector<WalkEntry> walks;
  std::vector<WalkScore> scores;
};

void score(WalkScore& s, Method m, double mean_m) {
  const std::vector<double> errors = {0.5 * mean_m, mean_m, 1.5 * mean_m};
  auto& ms = s.methods[static_cast<std::size_t>(m)];
  ms.ran = true;
  ms.position_errors_m = errors;
  ms.position_m = error_stats(errors);
}

// Datasets "floors" (12 groups, MPF scored), "trials" (40 groups) and "one-group"; every 60th walk
// failed. Each walk's figure is a small PNG at walks/NAME/trajectories.png under `dir`.
SyntheticSet synthetic_set(std::size_t count, const std::string& dir) {
  SyntheticSet set;
  std::mt19937 random(31);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const QImage thumbnail = [] {
    QImage image(48, 38, QImage::Format_RGB32);
    image.fill(Qt::white);
    return image;
  }();
  for (std::size_t w = 0; w < count; ++w) {
    WalkEntry e;
    const std::size_t kind = w % 3;
    e.dataset = kind == 0 ? "floors" : kind == 1 ? "trials" : "one-group";
    const std::size_t g = w / 3;
    e.group = kind == 0 ? "site" + std::to_string(g % 12 < 6 ? 1 : 2) + "/F" + std::to_string(g % 12)
              : kind == 1 ? "trial" + std::to_string(g % 40)
                          : "all of it";
    e.recording = "/data/" + e.dataset + "/" + std::to_string(w) + ".txt";
    e.name = e.dataset + "_" + std::string(90, 'x') + "_walk_" + std::to_string(w);
    WalkScore s;
    s.ok = w % 60 != 59;
    if (!s.ok) s.error = e.recording + ":12: error: " + std::string(400, 'e');
    s.has_methods = s.ok;
    s.steps = 100 + w;
    s.distance_m = 40.0 + 300.0 * unit(random);
    s.truth_points = 3;
    const double base_m = 1.0 + 0.01 * s.distance_m * unit(random);
    if (s.ok) {
      for (Method m : kAllMethods) {
        if (m == Method::mpf && kind != 0) continue;
        score(s, m, base_m * (0.6 + 0.9 * unit(random)));
      }
    }
    set.walks.push_back(e);
    set.scores.push_back(s);
    const std::string figure = dir + "/walks/" + e.name + "/trajectories.png";
    std::filesystem::create_directories(std::filesystem::path(figure).parent_path());
    thumbnail.save(QString::fromStdString(figure), "PNG");
  }
  return set;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class WalkSetReportAtScale : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    headway::test::widgets_test_app();
    dir_ = new TempDir;
    const SyntheticSet set = synthetic_set(420, dir_->str());
    const std::vector<DatasetFigures> figures = summarise_walk_set(set.walks, set.scores, kAllMethods, Method::ghd, 200);
    md_ = new std::string(summary_md(figures, Method::ghd, "Walk set: 420 walks"));
    widgets::WalkSetReport r;
    r.title = QStringLiteral("Headway: 420 walks");
    r.provenance = QStringLiteral("headway-cli evaluate ") + QString(3000, QLatin1Char('p')).replace(QLatin1Char('p'), QStringLiteral("a "));
    r.walks = set.walks;
    r.scores = set.scores;
    r.methods = kAllMethods;
    r.figures = figures;
    r.tables_md = QString::fromStdString(*md_);
    for (const WalkEntry& w : set.walks) {
      r.walk_figures.push_back(QStringLiteral("walks/%1/trajectories.png").arg(QString::fromStdString(w.name)));
      r.walk_links.push_back(QStringLiteral("walks/%1/").arg(QString::fromStdString(w.name)));
    }
    widgets::write_walk_set_report(dir_->str(), r);
    html_ = new std::string(read_file(dir_->file("report.html")));
  }
  static void TearDownTestSuite() {
    delete html_;
    delete md_;
    delete dir_;
  }
  static TempDir* dir_;
  static std::string* html_;
  static std::string* md_;
};
TempDir* WalkSetReportAtScale::dir_ = nullptr;
std::string* WalkSetReportAtScale::html_ = nullptr;
std::string* WalkSetReportAtScale::md_ = nullptr;

TEST_F(WalkSetReportAtScale, NoLineOfTheReportOrTheSummaryIsLongerThan2000Characters) {
  for (const auto& [name, text] : {std::pair{"report.html", html_}, std::pair{"summary.md", md_}}) {
    std::size_t longest = 0;
    for (const std::string& l : lines_of(*text)) longest = std::max(longest, l.size());
    EXPECT_LE(longest, kLongestLine) << name;
    EXPECT_GT(lines_of(*text).size(), 20u) << name;
  }
}

TEST_F(WalkSetReportAtScale, ItsImagesAreFilesBesideItLoadedLazily) {
  EXPECT_EQ(html_->find("base64"), std::string::npos);
  EXPECT_EQ(html_->find("data:"), std::string::npos);
  const QString html = QString::fromStdString(*html_);
  const QRegularExpression img(QStringLiteral("<img ([^>]*)>"));
  const QRegularExpression src(QStringLiteral("src=\"([^\"]+)\""));
  std::set<std::string> files;
  for (auto it = img.globalMatch(html); it.hasNext();) {
    const QString attributes = it.next().captured(1);
    EXPECT_TRUE(attributes.contains(QStringLiteral("loading=\"lazy\""))) << attributes.toStdString();
    const QString file = QUrl::fromPercentEncoding(src.match(attributes).captured(1).toUtf8());
    ASSERT_FALSE(file.isEmpty()) << attributes.toStdString();
    EXPECT_TRUE(std::filesystem::is_regular_file(dir_->file(file.toStdString()))) << file.toStdString();
    files.insert(file.toStdString());
  }
  // Per dataset the CDF, the sorted errors, the error against length and distance walked, and the
  // box plot per group.
  for (const char* dataset : {"floors", "trials", "one-group"}) {
    for (const char* kind : {"cdf", "sorted_walk_errors", "error_against_length", "error_growth", "errors_by_group"}) {
      EXPECT_EQ(files.count(std::string("figures/") + kind + "_" + dataset + ".png"), 1u) << kind << " " << dataset;
    }
  }
  // The worst walks' trajectories are referenced where they are, not copied.
  EXPECT_GT(count_of(*html_, "/trajectories.png\"><"), 0u);
  EXPECT_FALSE(std::filesystem::exists(dir_->file("figures/trajectories.png")));
}

TEST_F(WalkSetReportAtScale, ListsOfWalksStopAtTheTenWorstPerMethodAndSayHowManyMore) {
  // summary.md: under each dataset, at most 10 rows per method of the walks it harms.
  std::map<std::pair<std::string, std::string>, std::size_t> rows;  // (dataset, method): walks named
  std::string dataset;
  for (const std::string& l : lines_of(*md_)) {
    if (l.rfind("### ", 0) == 0) dataset = l.substr(4, l.find(' ', 4) - 4);
    for (Method m : kAllMethods) rows[{dataset, to_string(m)}] += l.rfind(std::string("| ") + to_string(m) + " | xxx", 0) == 0;
  }
  std::size_t named = 0;
  for (const auto& [key, n] : rows) {
    EXPECT_LE(n, kWorstWalksListed) << key.first << " " << key.second;
    named += n;
  }
  EXPECT_GT(named, kWorstWalksListed);
  EXPECT_GT(count_of(*md_, " more in walks.csv"), 0u) << *md_;
  EXPECT_NE(md_->find("per method the 10 furthest above it"), std::string::npos);
  // The report's gallery: at most the 10 worst of each of the six methods, and the count of the rest.
  const std::size_t gallery = count_of(*html_, "<figure>");
  EXPECT_GE(gallery, kWorstWalksListed);
  EXPECT_LE(gallery, kWorstWalksListed * kAllMethods.size());
  EXPECT_NE(html_->find("the other " + std::to_string(420 - gallery) + " are in the table below and in walks.csv"), std::string::npos);
}

TEST_F(WalkSetReportAtScale, EveryWalkIsARowThatLinksToItsOutputsAndTheTableSortsAndFilters) {
  const auto begin = html_->find("<table id=\"walks\">");
  ASSERT_NE(begin, std::string::npos);
  const std::string table = html_->substr(begin, html_->find("</table>", begin) - begin);
  EXPECT_EQ(count_of(table, "<tr><td>"), 420u);
  EXPECT_EQ(count_of(table, "<a href=\"walks/"), 2u * 420u);  // its outputs and its trajectories
  EXPECT_NE(table.find("<th data-method=\"rkhd\">RKHD (m)</th>"), std::string::npos);
  EXPECT_EQ(count_of(table, "class=\"fail\""), 7u);  // walks 59, 119, ..., 419
  // The filters: every group of every dataset and every method.
  EXPECT_NE(html_->find("<select id=\"walks-group\">"), std::string::npos);
  EXPECT_NE(html_->find("<option value=\"group:trials / trial39\">"), std::string::npos);
  EXPECT_NE(html_->find("<option value=\"group:floors / site2/F11\">"), std::string::npos);
  EXPECT_NE(html_->find("<option value=\"dataset:one-group\">"), std::string::npos);
  EXPECT_NE(html_->find("<select id=\"walks-method\">"), std::string::npos);
  EXPECT_NE(html_->find("<option value=\"mpf\">MPF</option>"), std::string::npos);
  // The script, inline: it sorts on a header's click and filters on a choice; nothing is fetched.
  const auto script = html_->find("<script>");
  ASSERT_NE(script, std::string::npos);
  EXPECT_NE(html_->find("addEventListener('click'", script), std::string::npos);
  EXPECT_NE(html_->find("rows.sort(", script), std::string::npos);
  EXPECT_NE(html_->find("group.addEventListener('change', filter)", script), std::string::npos);
  EXPECT_NE(html_->find("method.addEventListener('change', filter)", script), std::string::npos);
  EXPECT_EQ(html_->find("<script src"), std::string::npos);
  EXPECT_EQ(html_->find("http"), std::string::npos);
}

TEST_F(WalkSetReportAtScale, TheBoxPlotShowsTheLargestGroupsWhenThereAreMany) {
  const QImage box(QString::fromStdString(dir_->file("figures/errors_by_group_trials.png")));
  ASSERT_FALSE(box.isNull());
  EXPECT_GT(box.width(), box.height());  // 24 groups: wider than the others
  const QImage cdf(QString::fromStdString(dir_->file("figures/cdf_trials.png")));
  EXPECT_GT(box.width(), cdf.width());
}

}  // namespace
