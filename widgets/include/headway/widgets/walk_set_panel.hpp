// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The Walks panel: a set of walks (a manifest or a folder) found, read and evaluated with the
// current parameters off the GUI thread, one row per walk with every method's mean error (coloured
// from best to worst, sortable, filtered by group), and a Set tab with the report's figures and
// tables. Double-clicking a row asks to open that walk; the set's report exports as
// `headway-cli evaluate` writes it.
#include <QThreadPool>
#include <QWidget>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>

#include "headway/evaluation/set_summary.hpp"

class QComboBox;
class QHBoxLayout;
class QLabel;
class QProgressBar;
class QPushButton;
class QSortFilterProxyModel;
class QSpinBox;
class QTabWidget;
class QTableView;
class QTextBrowser;

namespace headway::widgets {

struct EvaluatedWalkSet;
struct FoundWalkSet;
struct SetFigureSpec;
class SetPageView;
class WalkSetTableModel;

class WalkSetPanel : public QWidget {
  Q_OBJECT
 public:
  explicit WalkSetPanel(QWidget* parent = nullptr);
  /// Cancels the evaluation and waits for the panel's work to stop (the walk being evaluated).
  ~WalkSetPanel() override;

  /// Reads a manifest or searches a folder in the background. When the set is found it replaces
  /// the panel's set (opened) and is evaluated with the options last given to evaluate(); when it
  /// cannot be read, openFailed says why and the panel keeps the set it had.
  void open_set(const QString& path);
  /// Trajectories brought beside Headway's methods in the sets opened from now on (the manifest's
  /// trajectory_NAME columns are brought as well).
  void set_brought(std::vector<BroughtTrajectory> given) { given_brought_ = std::move(given); }
  /// The set's brought trajectories, and its methods (Headway's, then the brought ones).
  const std::vector<BroughtTrajectory>& brought() const { return brought_; }
  const std::vector<Method>& methods() const { return methods_; }
  /// Evaluates the set with these options (again, when they change); the previous run is cancelled.
  /// While a set is being found, it is evaluated with them once found.
  void evaluate(const AnalysisOptions& options);
  void cancel();
  /// A set is being found or evaluated, or its figures drawn.
  bool busy() const;
  bool has_set() const { return !walks_.empty(); }
  const std::vector<WalkEntry>& walks() const { return walks_; }
  const std::optional<WalkSetResult>& result() const { return result_; }
  QString set_path() const { return path_; }
  /// Writes report.html, summary.md and walks.csv into a folder; throws std::runtime_error.
  void export_report(const QString& folder) const;
  /// The walks' table (its model is sorted and filtered: read the rows through table()->model()).
  QTableView* table() const { return table_; }
  /// Which group's walks the table shows: "all groups" first, then each group of the set.
  QComboBox* group_filter() const { return group_filter_; }
  /// How many seeds MPF is scored over (the panel's spin box; a change re-evaluates the set).
  QSpinBox* mpf_seeds() const { return mpf_seeds_; }
  QTabWidget* tabs() const { return tabs_; }
  /// The Set tab's page: the report's figures, then its tables.
  QTextBrowser* set_page() const;

 Q_SIGNALS:
  /// The user asked to open this walk (a double-click on its row).
  void openWalk(const headway::WalkEntry& walk);
  /// A set asked for by open_set was found: it is the panel's set now.
  void opened();
  /// A set asked for by open_set cannot be read: the error ("file:line: error: ...").
  void openFailed(const QString& error);
  /// An evaluation finished and is shown: the table, the figures and the tables (not emitted when
  /// cancelled).
  void evaluated();

 private:
  QHBoxLayout* build_status_bar();
  QTabWidget* build_tabs();
  void connect_controls();
  void take_found_set(const QString& path, FoundWalkSet found);
  void fill_group_filter();
  void fit_columns();
  void start_evaluation();
  void drop_evaluation();
  void take_evaluation(EvaluatedWalkSet evaluated);
  void draw_figures(std::uint64_t run, std::size_t figure);
  std::vector<WalkEntry> walks_;
  std::vector<BroughtTrajectory> given_brought_, brought_;
  std::vector<Method> methods_;
  QString path_;
  std::optional<WalkSetResult> result_;
  std::vector<DatasetFigures> figures_;
  std::vector<SetFigureSpec> figure_specs_;  ///< the report's figures, drawn one per turn of the event loop
  std::string summary_md_;
  QString tables_html_;
  std::uint64_t open_request_ = 0;  ///< the latest open_set; a set found for an earlier one is dropped
  bool finding_ = false;
  std::uint64_t run_ = 0;           ///< the latest evaluation; an earlier one's result is dropped
  bool running_ = false, drawing_ = false;
  std::shared_ptr<std::atomic<bool>> cancel_;
  std::shared_ptr<std::atomic<std::size_t>> done_;
  std::optional<AnalysisOptions> last_options_;  ///< what the set was last evaluated with
  QTabWidget* tabs_ = nullptr;
  WalkSetTableModel* model_ = nullptr;
  QSortFilterProxyModel* rows_shown_ = nullptr;
  QTableView* table_ = nullptr;
  SetPageView* set_page_ = nullptr;
  QLabel* status_ = nullptr;
  QComboBox* group_filter_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* cancel_button_ = nullptr;
  QPushButton* export_button_ = nullptr;
  QSpinBox* mpf_seeds_ = nullptr;
  QThreadPool pool_;  ///< the panel's work: a set found, a set evaluated (last member: waited for first)
};

}  // namespace headway::widgets
