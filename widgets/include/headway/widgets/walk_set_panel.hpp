// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The Walks panel: a set of walks (a manifest or a folder) evaluated with the current parameters
// in the background, one row per walk with every method's mean error (coloured from best to
// worst, sortable), and a Set tab with the error CDF and the summary table. Double-clicking a row
// asks to open that walk; the set's report exports as `headway-cli evaluate` writes it.
#include <QWidget>
#include <atomic>
#include <memory>
#include <optional>

#include "headway/evaluation/set_summary.hpp"

class QHBoxLayout;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QTabWidget;
class QTextBrowser;
template <class T>
class QFutureWatcher;
class QSpinBox;

namespace headway::widgets {

class ErrorCdfPlot;

class WalkSetPanel : public QWidget {
  Q_OBJECT
 public:
  explicit WalkSetPanel(QWidget* parent = nullptr);
  ~WalkSetPanel() override;

  /// Reads a manifest or searches a folder; throws InputError (or std::runtime_error) on a bad set,
  /// leaving the panel as it was.
  void open_set(const QString& path);
  /// Evaluates the set with these options (again, when they change); the previous run is cancelled.
  void evaluate(const AnalysisOptions& options);
  void cancel();
  bool busy() const;
  bool has_set() const { return !walks_.empty(); }
  const std::vector<WalkEntry>& walks() const { return walks_; }
  const std::optional<WalkSetResult>& result() const { return result_; }
  QString set_path() const { return path_; }
  /// Writes report.html, summary.md and walks.csv into a folder; throws std::runtime_error.
  void export_report(const QString& folder) const;
  QTableWidget* table() const { return table_; }
  /// How many seeds MPF is scored over (the panel's spin box; a change re-evaluates the set).
  QSpinBox* mpf_seeds() const { return mpf_seeds_; }

 Q_SIGNALS:
  /// The user asked to open this walk (a double-click on its row).
  void openWalk(const headway::WalkEntry& walk);
  /// An evaluation finished (not emitted when cancelled).
  void evaluated();

 private:
  QHBoxLayout* build_status_bar();
  QTabWidget* build_tabs();
  void connect_evaluation();
  void connect_controls();
  void show_result();
  void fill_table();
  std::vector<WalkEntry> walks_;
  QString path_;
  std::optional<WalkSetResult> result_;
  std::vector<DatasetFigures> figures_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  std::shared_ptr<std::atomic<std::size_t>> done_;
  QFutureWatcher<WalkSetResult>* watcher_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QTableWidget* table_ = nullptr;
  QTextBrowser* summary_ = nullptr;
  ErrorCdfPlot* cdf_ = nullptr;
  QLabel* status_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* cancel_button_ = nullptr;
  QPushButton* export_button_ = nullptr;
  QSpinBox* mpf_seeds_ = nullptr;
  std::optional<AnalysisOptions> last_options_;  ///< what the set was last evaluated with
};

}  // namespace headway::widgets
