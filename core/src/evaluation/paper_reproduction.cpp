// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/evaluation/paper_reproduction.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <map>

#include "headway/pipeline/analysis.hpp"
#include "headway/pipeline/method_registry.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/simulation/simulator.hpp"

namespace headway {
namespace {

std::string fmt(double v, int decimals = 2) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

Analysis run_scenario(const SimScenario& s, std::optional<std::pair<double, double>> start = std::nullopt) {
  const SimResult sim = simulate_walk(s);
  AnalysisOptions o;
  o.plan = sim.plan;
  o.pdr.step_k = s.step_k;  // the simulated walker's own K, as the paper calibrates K for its walkers
  if (start) {
    o.pdr.start_x_m = start->first;
    o.pdr.start_y_m = start->second;
  }
  return analyse(read_ipin_log(sim.ipin_log, s.name + ".txt"), o);
}

// Pooled heading errors per corridor, keyed by the whole degree of the corridor (125, 90, ...).
std::map<long, std::vector<double>> errors_per_corridor(const Analysis& a, Method m) {
  std::map<long, std::vector<double>> out;
  for (auto& [d, errors] : heading_errors_by_direction(a, m)) out[std::lround(d)] = std::move(errors);
  return out;
}

// The paper's Table 1: mean, max and min heading error (degrees) per corridor for OHD, LHD, KHD.
const std::map<long, std::array<double, 9>> kPaperTable1 = {
    {125, {16.34, 6.08, 5.95, 27.12, 11.21, 8.32, 0.75, 0.68, 0.25}},
    {90, {7.89, 4.56, 1.25, 13.23, 12.15, 3.12, 0.56, 0.23, 0.0}},
    {0, {13.12, 7.25, 2.23, 25.36, 21.25, 5.24, 0.25, 0.19, 0.0}},
    {270, {8.39, 6.56, 4.87, 32.25, 31.56, 28.96, 0.35, 0.18, 0.12}}};
// Table 2: min, mean, max position error (m) for OHPDR, GEPDR, LSMPDR, KFPDR.
constexpr std::array<std::array<double, 4>, 3> kPaperTable2 = {
    {{2.56, 2.16, 2.34, 0.32}, {12.03, 3.52, 4.43, 2.31}, {22.67, 5.27, 5.97, 3.84}}};
// Tables 3–5: per walker, STDE and RMSE (m) for OH, GH, LSM, KF.
using WalkerRow = std::array<double, 8>;
const std::map<std::string, std::array<WalkerRow, 6>> kPaperWalkerTables = {
    {"rectangle-3rd-floor",
     {{{0.794, 18.21, 0.044, 2.68, 0.114, 6.35, 0.047, 2.63}, {0.745, 17.43, 0.035, 2.55, 0.107, 6.26, 0.043, 2.54},
       {0.763, 17.39, 0.039, 2.66, 0.098, 6.07, 0.042, 2.57}, {0.729, 17.24, 0.032, 2.49, 0.086, 5.94, 0.036, 2.44},
       {0.736, 17.35, 0.037, 2.52, 0.099, 6.09, 0.045, 2.59}, {0.785, 18.01, 0.042, 2.62, 0.109, 6.32, 0.046, 2.60}}}},
    {"b-to-c-5th-floor",
     {{{0.643, 14.86, 0.022, 2.35, 0.104, 5.75, 0.036, 2.38}, {0.617, 14.42, 0.024, 2.22, 0.098, 5.48, 0.024, 2.02},
       {0.627, 14.52, 0.028, 2.29, 0.099, 5.65, 0.036, 2.28}, {0.618, 14.39, 0.023, 1.99, 0.094, 5.37, 0.024, 1.99},
       {0.632, 14.56, 0.025, 2.31, 0.098, 5.47, 0.026, 2.03}, {0.638, 14.65, 0.029, 2.32, 0.102, 5.68, 0.034, 2.36}}}},
    {"c-to-b-5th-floor",
     {{{0.534, 13.39, 0.032, 3.67, 0.094, 4.66, 0.038, 2.47}, {0.529, 12.99, 0.028, 3.64, 0.087, 4.63, 0.035, 2.24},
       {0.528, 13.19, 0.034, 3.87, 0.089, 4.65, 0.033, 2.31}, {0.516, 12.87, 0.029, 3.67, 0.086, 4.58, 0.029, 2.15},
       {0.524, 12.89, 0.034, 3.82, 0.092, 4.64, 0.031, 2.25}, {0.536, 13.40, 0.035, 3.92, 0.098, 4.70, 0.040, 2.52}}}}};

const char* kAreaTitle(const std::string& area) {
  if (area == "rectangle-3rd-floor") return "Table 3: rectangular corridor, 3rd floor";
  if (area == "b-to-c-5th-floor") return "Table 4: B → C, 5th floor (three right turns)";
  return "Table 5: C → B, 5th floor (three left turns)";
}

// The paper's four PDR methods in its tables' order: OHPDR, GEPDR, LSMPDR, KFPDR.
const std::vector<Method> kPaperMethods = paper_methods();

// Table 1: mean, max and min heading error per corridor of OHD, LHD and KHD.
void append_table1(std::string& md, const Analysis& sessi) {
  md += "### Table 1: heading error per corridor, SESSI 4th floor (degrees)\n\n";
  md += "| corridor | mean OHD | mean LHD | mean KHD | max OHD | max LHD | max KHD | min OHD | min LHD | min KHD |\n";
  md += "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  const auto h_ohd = errors_per_corridor(sessi, Method::ohd);
  const auto h_lhd = errors_per_corridor(sessi, Method::lhd);
  const auto h_khd = errors_per_corridor(sessi, Method::khd);
  for (long d : {125L, 90L, 0L, 270L}) {
    if (!h_ohd.count(d)) continue;
    const std::array<ErrorStats, 3> st{error_stats(h_ohd.at(d)), error_stats(h_lhd.at(d)), error_stats(h_khd.at(d))};
    const auto& p = kPaperTable1.at(d);
    md += "| " + std::to_string(d) + "° |";
    for (int k = 0; k < 3; ++k) md += " " + fmt(st[k].mean) + " (" + fmt(p[k]) + ") |";
    for (int k = 0; k < 3; ++k) md += " " + fmt(st[k].max) + " (" + fmt(p[3 + k]) + ") |";
    for (int k = 0; k < 3; ++k) md += " " + fmt(st[k].min) + " (" + fmt(p[6 + k]) + ") |";
    md += "\n";
  }
}

// Table 2: min, mean and max position error of the four methods.
void append_table2(std::string& md, const Analysis& sessi) {
  md += "\n### Table 2: position error, SESSI 4th floor, " + std::to_string(sessi.pdr().steps.size()) +
        " steps (metres)\n\n| | OHPDR (OHD) | GEPDR (GHD) | LSMPDR (LHD) | KFPDR (KHD) |\n| --- | --- | --- | --- | --- |\n";
  const char* rows[3] = {"min", "mean", "max"};
  for (int row = 0; row < 3; ++row) {
    md += std::string("| ") + rows[row] + " |";
    for (int k = 0; k < 4; ++k) {
      const ErrorStats& e = *sessi.result(kPaperMethods[static_cast<std::size_t>(k)]).position_error_m;
      const double v = row == 0 ? e.min : row == 1 ? e.mean : e.max;
      md += " " + fmt(v) + " (" + fmt(kPaperTable2[static_cast<std::size_t>(row)][static_cast<std::size_t>(k)]) + ") |";
    }
    md += "\n";
  }
}

// OHD's position error against the distance walked to each reference point.
struct ErrorGrowth {
  double slope = 0.0;  // least-squares slope, metres of error per metre walked
  double first_half_mean_m = 0.0, second_half_mean_m = 0.0;
  std::size_t points = 0;
};

ErrorGrowth ohd_error_growth(const Analysis& sessi) {
  const auto& e = sessi.ohd.position_errors_m;
  const auto& truth = sessi.recording().truth;
  std::vector<double> dist;
  double d = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    if (k > 0) d += std::hypot(truth[k].x_m - truth[k - 1].x_m, truth[k].y_m - truth[k - 1].y_m);
    dist.push_back(d);
  }
  const std::size_t n = std::min(e.size(), dist.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    sx += dist[k];
    sy += e[k];
    sxx += dist[k] * dist[k];
    sxy += dist[k] * e[k];
  }
  const double nn = static_cast<double>(n);
  ErrorGrowth g;
  g.points = n;
  g.slope = (nn * sxy - sx * sy) / (nn * sxx - sx * sx);
  double first = 0, second = 0;
  for (std::size_t k = 0; k < n; ++k) (k < n / 2 ? first : second) += e[k];
  g.first_half_mean_m = first / static_cast<double>(n / 2);
  g.second_half_mean_m = second / static_cast<double>(n - n / 2);
  return g;
}

// Tables 1 and 2 on the SESSI 4th floor, OHD's growing error and the paper's ordering of the means.
void append_sessi_tables(std::string& md, ReproductionReport& rep) {
  // The paper's start was set about 2 m off the true start (from WiFi): 1.6 m east, 1.2 m south.
  const Analysis sessi = run_scenario(scenario_by_name("sessi-4th-floor"), std::make_pair(1.6, -1.2));
  append_table1(md, sessi);
  append_table2(md, sessi);
  const double m_ohd = sessi.ohd.position_error_m->mean, m_lhd = sessi.lhd.position_error_m->mean,
               m_khd = sessi.khd.position_error_m->mean;
  rep.khd_below_lhd = m_khd < m_lhd;
  rep.khd_below_ohd = m_khd < m_ohd;
  const ErrorGrowth g = ohd_error_growth(sessi);
  rep.ohd_error_grows = g.slope > 0.0 && g.second_half_mean_m > g.first_half_mean_m;
  md += "\nOHD's error grows with the distance walked: " + fmt(100.0 * g.slope) +
        " m per 100 m (least-squares slope over the " + std::to_string(g.points) + " reference points); mean " +
        fmt(g.first_half_mean_m) + " m over the first half of them, " + fmt(g.second_half_mean_m) +
        " m over the second.\n";
  md += std::string("\nThe paper's ordering on this walk: KHD's mean error below LHD's: ") +
        (rep.khd_below_lhd ? "yes" : "no") + " (" + fmt(m_khd, 3) + " m against " + fmt(m_lhd, 3) +
        " m); below OHD's: " + (rep.khd_below_ohd ? "yes" : "no") + " (" + fmt(m_ohd) + " m).\n";
}

// One walker's position errors at the reference points of its two walks of an area, per method.
std::array<std::vector<double>, 4> pooled_walker_errors_m(const std::string& area, const SimWalker& walker,
                                                          std::size_t walker_index) {
  std::array<std::vector<double>, 4> pooled;
  for (int walk = 0; walk < 2; ++walk) {
    SimScenario s = with_walker(scenario_by_name(area), walker);
    s.seed = s.seed * 1000 + walker_index * 10 + static_cast<std::uint64_t>(walk);
    const Analysis a = run_scenario(s);
    for (std::size_t k = 0; k < 4; ++k) {
      const auto& e = a.result(kPaperMethods[k]).position_errors_m;
      pooled[k].insert(pooled[k].end(), e.begin(), e.end());
    }
  }
  return pooled;
}

// One of Tables 3–5: the six walkers' STDE and RMSE on an area, and the mean RMSE.
void append_walker_table(std::string& md, const std::string& area, const std::vector<SimWalker>& walkers) {
  md += std::string("\n### ") + kAreaTitle(area) + "\n\n";
  md += "| walker | STDE OH | RMSE OH | STDE GH | RMSE GH | STDE LSM | RMSE LSM | STDE KF | RMSE KF |\n";
  md += "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  std::array<double, 4> rmse_sum{};
  for (std::size_t w = 0; w < walkers.size(); ++w) {
    const std::array<std::vector<double>, 4> pooled = pooled_walker_errors_m(area, walkers[w], w);
    md += "| " + walkers[w].name + " |";
    const WalkerRow& p = kPaperWalkerTables.at(area)[w];
    for (std::size_t k = 0; k < 4; ++k) {
      const ErrorStats st = error_stats(pooled[k]);
      rmse_sum[k] += st.rmse;
      md += " " + fmt(st.std / std::sqrt(static_cast<double>(st.count)), 3) + " (" + fmt(p[2 * k], 3) + ") | " +
            fmt(st.rmse) + " (" + fmt(p[2 * k + 1]) + ") |";
    }
    md += "\n";
  }
  md += "| mean RMSE | | " + fmt(rmse_sum[0] / 6) + " | | " + fmt(rmse_sum[1] / 6) + " | | " + fmt(rmse_sum[2] / 6) +
        " | | " + fmt(rmse_sum[3] / 6) + " |\n";
}

// Figure 14: the mean position error of each method on the rectangle with a full circle at a corner.
void append_figure14(std::string& md) {
  const Analysis circle = run_scenario(scenario_by_name("circle-at-corner"));
  md += "\n### Figure 14: a full circle at a corner of the rectangle (mean position error, metres)\n\n";
  md += "| OHD | GHD | LHD | KHD |\n| --- | --- | --- | --- |\n|";
  for (Method m : kPaperMethods) md += " " + fmt(circle.result(m).position_error_m->mean) + " |";
  md += "\n";
}

}  // namespace

ReproductionReport reproduce_paper() {
  ReproductionReport rep;
  std::string& md = rep.markdown;
  md += "Generated by `headway-cli reproduce` from the simulator's scenarios (seeds fixed); "
        "ours first, the paper's in brackets.\n\n";
  append_sessi_tables(md, rep);
  // Tables 3–5: six walkers, two walks each, three areas.
  md += "\nTables 3–5: per walker, two walks pooled; RMSE = √(Σe²/n) and STDE = std/√n of the "
        "position errors at the reference points (metres).\n";
  const auto walkers = paper_walkers();
  for (const std::string area : {"rectangle-3rd-floor", "b-to-c-5th-floor", "c-to-b-5th-floor"}) {
    append_walker_table(md, area, walkers);
  }
  append_figure14(md);
  return rep;
}

}  // namespace headway
