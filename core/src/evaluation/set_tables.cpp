// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/evaluation/set_tables.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "headway/io/file_output.hpp"
#include "headway/pipeline/method_registry.hpp"

namespace headway {
namespace {

std::string csv_text(std::string s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += "\"\"";
    else if (c != '\n') out += c;
  }
  return out + "\"";
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string signed_num(double v, int decimals) { return (v > 0 ? "+" : "") + format_fixed(v, decimals); }

// A paired difference and its interval: "+0.12 (-0.05 … +0.30)"; ‡ where walks, not groups, were
// resampled; no interval where it says nothing (one walk), never one of zero width.
std::string interval_md(const MeanInterval& i) {
  if (!i.informative()) return signed_num(i.mean, 2) + " (no interval: one walk)";
  return signed_num(i.mean, 2) + " (" + signed_num(i.low, 2) + " … " + signed_num(i.high, 2) + ")" +
         (i.walks_resampled ? " ‡" : "");
}

nlohmann::json number_or_null(double v) { return std::isnan(v) ? nlohmann::json() : nlohmann::json(v); }

// The mean of the walks' scores within each dataset, NaN scores skipped.
std::map<std::string, double> per_dataset_mean(const std::vector<WalkEntry>& walks, const std::vector<double>& score) {
  std::map<std::string, std::pair<double, double>> acc;
  for (std::size_t w = 0; w < walks.size(); ++w) {
    if (std::isnan(score[w])) continue;
    auto& [s, n] = acc[walks[w].dataset];
    s += score[w];
    n += 1.0;
  }
  std::map<std::string, double> out;
  for (const auto& [d, sn] : acc) out[d] = sn.first / sn.second;
  return out;
}

std::vector<std::string> dataset_order(const std::vector<WalkEntry>& walks) {
  std::vector<std::string> names;
  for (const WalkEntry& w : walks) {
    if (std::find(names.begin(), names.end(), w.dataset) == names.end()) names.push_back(w.dataset);
  }
  return names;
}

}  // namespace

std::string SweepPoint::label() const {
  std::string s;
  for (const auto& [name, v] : values) {
    if (!s.empty()) s += ' ';
    std::string text = format_fixed(v, 6);
    while (text.find('.') != std::string::npos && (text.back() == '0' || text.back() == '.')) {
      const bool dot = text.back() == '.';
      text.pop_back();
      if (dot) break;
    }
    s += name + "=" + text;
  }
  return s;
}

std::string fold_of(const WalkEntry& w, const std::string& column) {
  if (column == "group") return w.group;
  if (column == "dataset") return w.dataset;
  if (column == "recording") return w.recording;
  const auto it = w.other_columns.find(column);
  return it == w.other_columns.end() ? std::string() : it->second;
}

std::string walks_csv(const std::vector<WalkEntry>& walks, const std::vector<WalkScore>& scores,
                      const std::vector<Method>& methods) {
  std::string csv =
      "dataset,group,recording,method,steps,distance_m,truth_points,mean_m,p75_m,max_m,rmse_m,heading_error_deg,error_growth_m_per_100m,status\n";
  for (std::size_t w = 0; w < walks.size(); ++w) {
    const WalkEntry& e = walks[w];
    const WalkScore& s = scores[w];
    const std::string head = csv_text(e.dataset) + ',' + csv_text(e.group) + ',' + csv_text(e.recording) + ',';
    if (!s.ok) {
      csv += head + ",,,,,,,,,,," + csv_text("failed: " + s.error) + '\n';
      continue;
    }
    for (Method m : methods) {
      const WalkMethodScore& ms = s.score(m);
      // MPF on a walk without walls: no row rather than an empty one
      if (!is_brought(m) && s.has_methods && !ms.ran) continue;
      csv += head + to_string(m) + ',' + std::to_string(s.steps) + ',' + format_fixed(s.distance_m, 2) + ',' +
             std::to_string(s.truth_points) + ',';
      if (ms.position_m) {
        csv += format_fixed(ms.position_m->mean, 3) + ',' + format_fixed(ms.position_m->p75, 3) + ',' +
               format_fixed(ms.position_m->max, 3) + ',' + format_fixed(ms.position_m->rmse, 3) + ',';
      } else {
        csv += ",,,,";
      }
      csv += (ms.heading_vs_truth_deg ? format_fixed(ms.heading_vs_truth_deg->mean, 3) : std::string()) + ',';
      const std::optional<double> growth = error_growth_m_per_100m(s, m);
      csv += (growth ? format_fixed(*growth, 3) : std::string()) + ',';
      csv += !ms.error.empty()                      ? csv_text("failed: " + ms.error)
             : !s.has_methods && !is_brought(m) ? "no corridor directions"
             : ms.position_m                    ? "ok"
                                                : "no truth point after the start";
      if (s.repeats) csv += "; the same bytes as " + walks[*s.repeats].name;
      csv += '\n';
    }
  }
  return csv;
}

namespace {
// The field's figures of the dataset's pooled errors and the error's growth with distance walked.
std::string pooled_table_md(const DatasetFigures& d) {
  std::string md = "| method | p50 (CEP) | p75 (EvAAL) | p90 | p95 (CE95) | error growth, m/100 m |\n"
                   "| --- | --- | --- | --- | --- | --- |\n";
  bool any = false;
  for (const MethodSetFigures& f : d.methods) {
    if (f.walks == 0) continue;
    any = true;
    md += "| " + std::string(to_string(f.method)) + " | " + format_fixed(f.pooled_p50_m, 2) + " | " +
          format_fixed(f.pooled_p75_m, 2) + " | " + format_fixed(f.pooled_p90_m, 2) + " | " + format_fixed(f.pooled_p95_m, 2) +
          " | " + (f.median_growth_m_per_100m ? format_fixed(*f.median_growth_m_per_100m, 2) : std::string("–"));
    if (f.median_growth_m_per_100m && f.growth_walks < f.walks) md += " (" + std::to_string(f.growth_walks) + " walks)";
    md += " |\n";
  }
  return any ? md + "\n" : std::string();
}
}  // namespace

nlohmann::json summary_json(const std::vector<DatasetFigures>& figures, Method baseline) {
  nlohmann::json out = nlohmann::json::object();
  out["baseline"] = to_string(baseline);
  out["metric"] = "mean position error at the truth points after the start, per walk; then over walks";
  nlohmann::json datasets = nlohmann::json::array();
  for (const DatasetFigures& d : figures) {
    nlohmann::json j = {{"dataset", d.dataset}, {"walks", d.walks}, {"failed", d.failed}, {"without_truth", d.without_truth}};
    if (d.repeated) j["repeated"] = d.repeated;
    nlohmann::json methods = nlohmann::json::object();
    for (const MethodSetFigures& f : d.methods) {
      nlohmann::json m = {{"walks", f.walks},
                          {"mean_of_walk_means_m", f.mean_of_means_m},
                          {"median_of_walk_means_m", f.median_of_means_m},
                          {"pooled_p75_m", f.pooled_p75_m},
                          {"pooled_p50_m", f.pooled_p50_m},
                          {"pooled_p90_m", f.pooled_p90_m},
                          {"pooled_p95_m", f.pooled_p95_m},
                          {"ce95_m", f.pooled_p95_m},
                          {"evaal_score_m", f.pooled_p75_m},
                          {"reference_points", f.pooled_errors_m.size()},
                          {"best_on_walks", f.best_on},
                          {"harms_vs_ohd", f.harms},
                          {"helps_vs_ohd", f.helps}};
      nlohmann::json harmed = nlohmann::json::array();
      for (const auto& v : f.harmed_walks) harmed.push_back({{"walk", v.name}, {"mean_m", v.mean_m}, {"ohd_m", v.ohd_m}});
      m["harmed_walks"] = harmed;
      if (f.median_growth_m_per_100m) {
        m["error_growth_m_per_100m"] = {{"median_over_walks", *f.median_growth_m_per_100m}, {"walks", f.growth_walks}};
      }
      if (f.walks == 0) m = {{"walks", 0}, {"note", "no walk with a position error"}};
      if (f.minus_baseline_m) {
        m["minus_" + std::string(to_string(baseline)) + "_m"] = {{"mean", f.minus_baseline_m->mean},
                                                                 {"ci95_low", f.minus_baseline_m->low},
                                                                 {"ci95_high", f.minus_baseline_m->high},
                                                                 {"resamples", f.minus_baseline_m->resamples},
                                                                 {"resampled", f.minus_baseline_m->walks_resampled ? "walks" : "groups"},
                                                                 {"groups", f.minus_baseline_m->groups},
                                                                 {"informative", f.minus_baseline_m->informative()}};
      }
      methods[to_string(f.method)] = m;
    }
    j["methods"] = methods;
    datasets.push_back(j);
  }
  out["datasets"] = datasets;
  return out;
}

namespace {
// The walks scored for a dataset: the most any method has (MPF may have fewer).
std::size_t most_walks(const DatasetFigures& d) {
  std::size_t n = 0;
  for (const MethodSetFigures& f : d.methods) n = std::max(n, f.walks);
  return n;
}

// The walks each method harms (worse than OHD by more than 30 % and 1 m): a table of the
// kWorstWalksListed by most metres over OHD per method, and how many more.
std::string harmed_walks_md(const DatasetFigures& d) {
  const std::string prefix = d.dataset + "_";  // under its dataset's heading: the names without it
  std::string rows;
  for (const MethodSetFigures& f : d.methods) {
    if (f.harmed_walks.empty()) continue;
    std::vector<MethodSetFigures::HarmedWalk> worst = f.harmed_walks;
    std::stable_sort(worst.begin(), worst.end(), [](const auto& a, const auto& b) { return a.mean_m - a.ohd_m > b.mean_m - b.ohd_m; });
    const std::string method = to_string(f.method);
    for (std::size_t k = 0; k < std::min(worst.size(), kWorstWalksListed); ++k) {
      const auto& v = worst[k];
      const std::string name = v.name.rfind(prefix, 0) == 0 ? v.name.substr(prefix.size()) : v.name;
      rows += "| " + method + " | " + name + " | " + format_fixed(v.mean_m, 2) + " | " + format_fixed(v.ohd_m, 2) + " | " +
              signed_num(v.mean_m - v.ohd_m, 2) + " |\n";
    }
    if (worst.size() > kWorstWalksListed) {
      rows += "| " + method + " | " + std::to_string(worst.size() - kWorstWalksListed) +
              " more in walks.csv (listed in summary.json's harmed_walks) | | | |\n";
    }
  }
  if (rows.empty()) return {};
  return "Harmed: the walks on which a method is worse than OHD by more than 30 % and 1 m, per method the " +
         std::to_string(kWorstWalksListed) + " furthest above it:\n\n| method | walk | error | OHD | difference |\n"
         "| --- | --- | --- | --- | --- |\n" + rows + "\n";
}
}  // namespace

std::string with_mpf_seeds_note(std::string md, int mpf_seeds, std::uint64_t first_seed) {
  if (mpf_seeds <= 1) return md;
  const std::string note = "MPF's figures are its mean error at each truth point over " + std::to_string(mpf_seeds) +
                           " runs (seeds " + std::to_string(first_seed) + " to " +
                           std::to_string(first_seed + static_cast<std::uint64_t>(mpf_seeds) - 1) +
                           "; the walks' own outputs are the first seed's).\n\n";
  const auto first = md.find("\n### ");
  md.insert(first == std::string::npos ? md.size() : first + 1, note);
  return md;
}

std::string summary_md(const std::vector<DatasetFigures>& figures, Method baseline, const std::string& title) {
  const std::string b = to_string(baseline);
  std::string md = "## " + title + "\n\n";
  md += "Mean position error at the truth points after the start (m): the mean and median over walks of each "
        "walk's mean, the p75 of every reference point pooled, the walks on which the method is best, the walks "
        "it harms and helps (worse, or better, than OHD by more than 30 % and 1 m), and the mean paired "
        "difference to " + b + " with its 95 % bootstrap interval (groups resampled, 10,000 times; walks where a "
        "dataset has fewer than " + std::to_string(kLeastBootstrapGroups) + " groups, marked ‡).\n\n";
  for (const DatasetFigures& d : figures) {
    md += "### " + d.dataset + " (" + std::to_string(d.walks) + " walks";
    if (d.failed) md += ", " + std::to_string(d.failed) + " failed";
    if (d.repeated) md += ", " + std::to_string(d.repeated) + " repeating another byte for byte";
    if (d.without_truth) md += ", " + std::to_string(d.without_truth) + " without truth or directions";
    md += ")\n\n| method | mean | median | pooled p75 | best on | harms | helps | − " + b + " (95 % CI) |\n";
    md += "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    const std::size_t scored = most_walks(d);
    for (const MethodSetFigures& f : d.methods) {
      const std::string name = to_string(f.method);
      if (f.walks == 0) {
        md += "| " + name + " | no walk with a position error" +
              (f.method == Method::mpf ? std::string(" (MPF needs a plan with walls)") : std::string()) + " | | | | | | |\n";
        continue;
      }
      const std::string label = f.walks < scored ? name + " (" + std::to_string(f.walks) + " walks)" : name;
      md += "| " + label + " | " + format_fixed(f.mean_of_means_m, 2) + " | " +
            format_fixed(f.median_of_means_m, 2) + " | " + format_fixed(f.pooled_p75_m, 2) + " | " +
            std::to_string(f.best_on) + " | " + std::to_string(f.harms) + " | " + std::to_string(f.helps) + " | ";
      md += (f.minus_baseline_m ? interval_md(*f.minus_baseline_m) : std::string("baseline")) + " |\n";
    }
    md += "\n" + pooled_table_md(d);
    for (const MethodSetFigures& f : d.methods) {
      if (!f.minus_baseline_m || !f.minus_baseline_m->walks_resampled) continue;
      md += "‡ " + std::to_string(f.minus_baseline_m->groups) + " group" + (f.minus_baseline_m->groups == 1 ? "" : "s") +
            ", fewer than " + std::to_string(kLeastBootstrapGroups) + ": the interval resamples walks, not groups, and is " +
            "too narrow where walks of a group are alike.\n\n";
      break;
    }
    // Which walks are harmed (once, under their dataset; not again under "all").
    if (d.dataset == "all" && figures.size() > 1) continue;
    md += harmed_walks_md(d);
  }
  return md;
}

std::string headline_md(const std::vector<DatasetFigures>& figures, Method baseline, Method highlight) {
  if (figures.empty()) return {};
  std::string md = "| walks |";
  for (const MethodSetFigures& f : figures.front().methods) {
    md += " " + upper(to_string(f.method)) + " |";
  }
  md += " " + upper(to_string(highlight)) + " − " + upper(to_string(baseline)) + " (95 % CI) |\n| --- |";
  for (std::size_t k = 0; k < figures.front().methods.size(); ++k) md += " --- |";
  md += " --- |\n";
  for (const DatasetFigures& d : figures) {
    md += "| " + d.dataset + " (" + std::to_string(d.walks) + ") |";
    // A method scored on fewer walks (MPF: only where the plan has walls) shows its count and is not
    // compared for the bold: its mean is over other walks.
    const std::size_t scored = most_walks(d);
    double best = 1e300;
    for (const MethodSetFigures& f : d.methods) {
      if (f.walks == scored) best = std::min(best, f.mean_of_means_m);
    }
    std::string ci = "–";
    for (const MethodSetFigures& f : d.methods) {
      std::string v = f.walks ? format_fixed(f.mean_of_means_m, 2) : std::string("–");
      if (f.walks == scored && f.walks && format_fixed(f.mean_of_means_m, 2) == format_fixed(best, 2)) v = "**" + v + "**";
      if (f.walks && f.walks < scored) v += " (" + std::to_string(f.walks) + ")";
      md += " " + v + " |";
      if (f.method == highlight && f.minus_baseline_m) {
        ci = interval_md(*f.minus_baseline_m);
      }
    }
    md += " " + ci + " |\n";
  }
  if (md.find("‡") != std::string::npos) {
    md += "\n‡ fewer than " + std::to_string(kLeastBootstrapGroups) +
          " groups in the row: its interval resamples walks, not groups, and is too narrow where walks of a group are alike.\n";
  }
  return md;
}

std::string sweep_csv(const std::vector<SweepPoint>& grid, const std::vector<std::vector<DatasetFigures>>& figures) {
  std::string csv;
  for (const auto& [name, v] : grid.front().values) csv += name + ',';
  csv += "dataset,method,walks,mean_m,median_m,pooled_p75_m,harms_vs_ohd,helps_vs_ohd\n";
  for (std::size_t i = 0; i < grid.size(); ++i) {
    std::string head;
    for (const auto& [name, v] : grid[i].values) head += format_fixed(v, 6) + ',';
    for (const DatasetFigures& d : figures[i]) {
      for (const MethodSetFigures& f : d.methods) {
        csv += head + csv_text(d.dataset) + ',' + to_string(f.method) + ',' + std::to_string(f.walks) + ',';
        if (f.walks > 0) {
          csv += format_fixed(f.mean_of_means_m, 4) + ',' + format_fixed(f.median_of_means_m, 4) + ',' +
                 format_fixed(f.pooled_p75_m, 4) + ',' + std::to_string(f.harms) + ',' + std::to_string(f.helps);
        } else {
          csv += ",,,,";
        }
        csv += '\n';
      }
    }
  }
  return csv;
}

nlohmann::json cross_validation_json(const std::vector<SweepPoint>& grid, const std::vector<WalkEntry>& walks,
                                     const std::vector<MethodCrossValidation>& cvs, const std::string& folds) {
  nlohmann::json out = {{"folds", folds}, {"criterion", "mean over datasets of the mean of the training walks' mean errors"}};
  nlohmann::json methods = nlohmann::json::object();
  for (const MethodCrossValidation& m : cvs) {
    nlohmann::json j;
    j["in_sample_best"] = grid[m.cv.in_sample_best].label();
    nlohmann::json criterion = nlohmann::json::array();
    for (double c : m.cv.criterion) criterion.push_back(number_or_null(c));
    j["criterion_per_point"] = criterion;
    nlohmann::json fold_list = nlohmann::json::array();
    for (const auto& f : m.cv.folds) fold_list.push_back({{"held_out", f.group}, {"chosen", grid[f.chosen].label()}});
    j["folds"] = fold_list;
    const auto cv_means = per_dataset_mean(walks, m.cv.walk_score);
    const auto in_sample = per_dataset_mean(walks, m.cv.in_sample_walk_score);
    nlohmann::json per = nlohmann::json::object();
    for (const auto& [d, v] : cv_means) per[d] = {{"cross_validated_m", v}, {"in_sample_m", number_or_null(in_sample.count(d) ? in_sample.at(d) : NAN)}};
    j["datasets"] = per;
    methods[to_string(m.method)] = j;
  }
  out["methods"] = methods;
  return out;
}

std::string cross_validation_md(const std::vector<SweepPoint>& grid, const std::vector<WalkEntry>& walks,
                                const std::vector<MethodCrossValidation>& cvs, const std::string& folds) {
  const std::vector<std::string> datasets = dataset_order(walks);
  std::string md = "## Cross-validation (leave one " + folds + " out)\n\n";
  md += "For each " + folds + ", the value with the lowest error on the other " + folds +
        "s (the mean over datasets of their mean walk error) is scored on the held-out " + folds +
        "; the cross-validated figure is the mean over walks of those held-out scores. The in-sample figure is the "
        "best value's on every walk, which flatters it.\n\n| method |";
  for (const std::string& d : datasets) md += " " + d + " cross-validated | " + d + " in-sample |";
  md += " in-sample best | chosen per fold |\n| --- |";
  for (std::size_t k = 0; k < datasets.size(); ++k) md += " --- | --- |";
  md += " --- | --- |\n";
  for (const MethodCrossValidation& m : cvs) {
    const auto cv_means = per_dataset_mean(walks, m.cv.walk_score);
    const auto in_sample = per_dataset_mean(walks, m.cv.in_sample_walk_score);
    md += "| " + std::string(to_string(m.method)) + " |";
    auto cell = [](const std::map<std::string, double>& means, const std::string& d) {
      const auto it = means.find(d);
      return it == means.end() || std::isnan(it->second) ? std::string("–") : format_fixed(it->second, 2);
    };
    for (const std::string& d : datasets) md += " " + cell(cv_means, d) + " | " + cell(in_sample, d) + " |";
    md += " " + grid[m.cv.in_sample_best].label() + " |";
    std::map<std::string, int> chosen;
    for (const auto& f : m.cv.folds) ++chosen[grid[f.chosen].label()];
    std::string list;
    for (const auto& [label, n] : chosen) list += (list.empty() ? "" : ", ") + label + " ×" + std::to_string(n);
    md += " " + list + " |\n";
  }
  return md + "\n";
}

}  // namespace headway
