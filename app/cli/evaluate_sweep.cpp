// SPDX-License-Identifier: GPL-3.0-or-later
#include "evaluate_sweep.hpp"

#include <cmath>

#include "headway/io/file_output.hpp"
#include "headway/widgets/walk_set_plots.hpp"

namespace headway::cli {
namespace {

// Each method's leave-one-group-out cross-validation over the grid (variants 1...).
std::vector<MethodCrossValidation> cross_validate(const EvaluateRequest& r, const std::vector<WalkEntry>& walks,
                                                  const WalkSetResult& result) {
  std::vector<std::string> fold_labels, datasets;
  for (const WalkEntry& w : walks) {
    fold_labels.push_back(fold_of(w, *r.folds));
    datasets.push_back(w.dataset);
  }
  std::vector<MethodCrossValidation> cvs;
  for (Method m : r.methods) {
    std::vector<std::vector<double>> score;
    for (std::size_t v = 1; v < r.variants.size(); ++v) {
      std::vector<double> s;
      for (const WalkScore& ws : result.scores[v]) s.push_back(ws.ok ? ws.mean_m(m) : std::nan(""));
      score.push_back(std::move(s));
    }
    cvs.push_back({m, leave_one_group_out(score, fold_labels, datasets)});
  }
  return cvs;
}

// summary.md's "Sweep": each grid point's mean per method and dataset.
std::string sweep_table_md(const EvaluateRequest& r, const std::vector<std::vector<DatasetFigures>>& sweep_figures) {
  std::string md = "## Sweep\n\n| point |";
  for (Method m : r.methods) md += std::string(" ") + to_string(m) + " |";
  md += " dataset |\n| --- |";
  for (std::size_t k = 0; k < r.methods.size(); ++k) md += " --- |";
  md += " --- |\n";
  for (std::size_t i = 0; i < r.grid.size(); ++i) {
    for (const DatasetFigures& d : sweep_figures[i]) {
      md += "| " + r.grid[i].label() + " |";
      for (const MethodSetFigures& f : d.methods) md += " " + (f.walks ? format_fixed(f.mean_of_means_m, 2) : std::string("–")) + " |";
      md += " " + d.dataset + " |\n";
    }
  }
  return md + "\n";
}

// One sensitivity figure per dataset, each method's mean over the grid points, written to
// r.out/sweep_DATASET.png; returns the files' names.
std::vector<std::string> write_sweep_figures(const EvaluateRequest& r, const std::vector<std::vector<DatasetFigures>>& sweep_figures) {
  std::vector<std::string> files;
  for (std::size_t di = 0; di < sweep_figures.front().size(); ++di) {
    std::vector<double> x;
    QStringList labels;
    for (std::size_t i = 0; i < r.grid.size(); ++i) {
      x.push_back(r.sweeps.size() == 1 ? r.grid[i].values.front().second : static_cast<double>(i));
      if (r.sweeps.size() > 1) labels << QString::fromStdString(r.grid[i].label());
    }
    std::vector<std::vector<double>> y(r.methods.size(), std::vector<double>(r.grid.size()));
    for (std::size_t k = 0; k < r.methods.size(); ++k) {
      for (std::size_t i = 0; i < r.grid.size(); ++i) {
        const MethodSetFigures& f = sweep_figures[i][di].methods[k];
        y[k][i] = f.walks ? f.mean_of_means_m : std::nan("");
      }
    }
    widgets::SweepPlot plot;
    const QString name = QString::fromStdString(sweep_figures.front()[di].dataset);
    const QString axis = r.sweeps.size() == 1 ? QString::fromStdString(std::string(r.sweeps.front().row->key)) : QObject::tr("grid point");
    plot.show_sweep(QObject::tr("Sensitivity, %1").arg(name), axis, x, labels, r.methods, y);
    files.push_back("sweep_" + name.toStdString() + ".png");
    write_file_atomically(r.out + "/" + files.back(), widgets::plot_png(plot, 720, 440).toStdString());
  }
  return files;
}
}  // namespace

SweepOutputs write_sweep_outputs(const EvaluateRequest& r, const std::vector<WalkEntry>& walks, const WalkSetResult& result,
                                 nlohmann::json& summary) {
  SweepOutputs out;
  if (r.grid.empty()) return out;
  std::vector<std::vector<DatasetFigures>> sweep_figures;
  for (std::size_t v = 1; v < r.variants.size(); ++v) {
    sweep_figures.push_back(summarise_walk_set(walks, result.scores[v], r.methods, r.baseline, 0));
  }
  write_file_atomically(r.out + "/sweep.csv", sweep_csv(r.grid, sweep_figures));
  nlohmann::json points = nlohmann::json::array();
  for (const SweepPoint& p : r.grid) points.push_back(p.label());
  summary["sweep"] = {{"points", points}};
  if (r.folds) {
    const std::vector<MethodCrossValidation> cvs = cross_validate(r, walks, result);
    summary["sweep"]["cross_validation"] = cross_validation_json(r.grid, walks, cvs, *r.folds);
    out.md += cross_validation_md(r.grid, walks, cvs, *r.folds);
  }
  out.md += sweep_table_md(r, sweep_figures);
  if (r.report) out.figures = write_sweep_figures(r, sweep_figures);
  return out;
}

}  // namespace headway::cli
