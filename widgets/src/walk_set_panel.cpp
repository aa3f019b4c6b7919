// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/walk_set_panel.hpp"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSortFilterProxyModel>
#include <QSpinBox>
#include <QStyle>
#include <QTabWidget>
#include <QTableView>
#include <QTextDocument>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <map>
#include <thread>

#include "headway/evaluation/set_tables.hpp"
#include "headway/io/file_output.hpp"
#include "headway/widgets/walk_set_report.hpp"
#include "set_figures.hpp"
#include "set_page_view.hpp"
#include "walk_set_background.hpp"
#include "walk_set_table_model.hpp"

namespace headway::widgets {

WalkSetPanel::WalkSetPanel(QWidget* parent) : QWidget(parent) {
  pool_.setMaxThreadCount(2);  // a set found beside the evaluation of the one before
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(build_status_bar());
  layout->addWidget(build_tabs(), 1);
  connect_controls();
}

WalkSetPanel::~WalkSetPanel() {
  cancel();
  pool_.waitForDone();
}

// The status line, the group filter, MPF's seeds, the progress, cancel and export.
QHBoxLayout* WalkSetPanel::build_status_bar() {
  auto* bar = new QHBoxLayout;
  status_ = new QLabel(tr("No walk set: File › Open walk set"), this);
  status_->setWordWrap(true);
  group_filter_ = new QComboBox(this);
  group_filter_->setToolTip(tr("Show the walks of one group (a floor, a trial) or of every group"));
  group_filter_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  group_filter_->setEnabled(false);
  progress_ = new QProgressBar(this);
  progress_->setVisible(false);
  progress_->setMinimumWidth(160);
  progress_->setFormat(tr("%v of %m walks"));
  cancel_button_ = new QPushButton(tr("Cancel"), this);
  cancel_button_->setVisible(false);
  export_button_ = new QPushButton(tr("Export report…"), this);
  export_button_->setEnabled(false);
  // MPF draws random numbers: its figures over several seeds, not one seed's luck (evaluate --mpf-seeds).
  mpf_seeds_ = new QSpinBox(this);
  mpf_seeds_->setRange(1, 16);
  mpf_seeds_->setValue(1);
  mpf_seeds_->setPrefix(tr("MPF seeds: "));
  mpf_seeds_->setToolTip(tr("MPF runs this many times per walk (seeds S, S+1, …) and is scored by its mean error at each truth point"));
  bar->addWidget(status_, 1);
  bar->addWidget(group_filter_);
  bar->addWidget(mpf_seeds_);
  bar->addWidget(progress_);
  bar->addWidget(cancel_button_);
  bar->addWidget(export_button_);
  return bar;
}

// The tabs: the walks' table (sorted and filtered by a proxy, one column per method) and the set's page.
QTabWidget* WalkSetPanel::build_tabs() {
  tabs_ = new QTabWidget(this);
  model_ = new WalkSetTableModel(this);
  rows_shown_ = new QSortFilterProxyModel(this);
  rows_shown_->setSourceModel(model_);
  rows_shown_->setSortRole(WalkSetTableModel::kSortRole);
  rows_shown_->setFilterRole(WalkSetTableModel::kGroupKeyRole);
  table_ = new QTableView(this);
  table_->setModel(rows_shown_);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->horizontalHeader()->setSortIndicator(-1, Qt::AscendingOrder);  // the set's order until a header is clicked
  table_->setSortingEnabled(true);
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 8);
  // Sized by fit_columns: ResizeToContents would lay out every cell's text again at each sort,
  // filter or new score, hundreds of milliseconds on a set of hundreds of walks.
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  tabs_->addTab(table_, tr("Walks"));
  set_page_ = new SetPageView(this);
  set_page_->setOpenLinks(false);
  set_page_->document()->setDefaultStyleSheet(QStringLiteral("th, td { padding: 1px 8px; } th { text-align: left; }"));
  tabs_->addTab(set_page_, tr("Set"));
  return tabs_;
}

QTextBrowser* WalkSetPanel::set_page() const { return set_page_; }

// MPF's seeds re-evaluate, the group filter filters, export writes the report, a double click opens
// a walk, cancel cancels, a timer shows the progress.
void WalkSetPanel::connect_controls() {
  connect(mpf_seeds_, &QSpinBox::valueChanged, this, [this] {
    if (last_options_ && !walks_.empty() && !finding_) start_evaluation();
  });
  connect(group_filter_, &QComboBox::currentIndexChanged, this, [this] {
    const QString key = group_filter_->currentData().toString();
    rows_shown_->setFilterRegularExpression(key.isEmpty() ? QRegularExpression()
                                                          : QRegularExpression(QLatin1Char('^') + QRegularExpression::escape(key) + QLatin1Char('$')));
  });
  connect(export_button_, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export the walk set's report to"));
    if (dir.isEmpty()) return;
    try {
      export_report(dir);
      status_->setText(tr("Report written to %1").arg(dir));
    } catch (const std::exception& e) {
      QMessageBox::warning(this, tr("Export failed"), QString::fromStdString(e.what()));
    }
  });
  connect(table_, &QTableView::doubleClicked, this, [this](const QModelIndex& index) {
    const auto walk = index.data(WalkSetTableModel::kWalkIndexRole).toULongLong();
    if (index.isValid() && walk < walks_.size()) Q_EMIT openWalk(walks_[walk]);
  });
  connect(cancel_button_, &QPushButton::clicked, this, &WalkSetPanel::cancel);
  auto* timer = new QTimer(this);  // progress from the workers' counter
  connect(timer, &QTimer::timeout, this, [this] {
    if (done_ && running_) progress_->setValue(static_cast<int>(done_->load()));
  });
  timer->start(100);
}

void WalkSetPanel::open_set(const QString& path) {
  const std::uint64_t request = ++open_request_;
  finding_ = true;
  status_->setText(tr("Finding the walks of %1…").arg(QFileInfo(path).fileName()));
  auto* watcher = new QFutureWatcher<FoundWalkSet>(this);
  connect(watcher, &QFutureWatcher<FoundWalkSet>::finished, this, [this, watcher, request, path] {
    watcher->deleteLater();
    if (request == open_request_) take_found_set(path, watcher->result());
  });
  watcher->setFuture(QtConcurrent::run(&pool_, [p = path.toStdString(), given = given_brought_] { return find_walk_set(p, given); }));
}

// The set found replaces the panel's (whose evaluation stops); a set that cannot be read leaves it.
void WalkSetPanel::take_found_set(const QString& path, FoundWalkSet found) {
  finding_ = false;
  if (!found.error.empty()) {
    const QString error = QString::fromStdString(found.error);
    status_->setText(has_set() ? tr("%1 (still showing %2)").arg(error, QFileInfo(path_).fileName()) : error);
    Q_EMIT openFailed(error);
    return;
  }
  drop_evaluation();
  walks_ = std::move(found.walks);
  brought_ = std::move(found.brought);
  methods_ = std::move(found.methods);
  path_ = path;
  result_.reset();
  figures_.clear();
  figure_specs_.clear();
  summary_md_.clear();
  tables_html_.clear();
  model_->set_walks(walks_, methods_);
  fit_columns();
  fill_group_filter();
  set_page_->clear_figures();
  set_page_->show_page(tr("<p>The set's figures and tables, as in its report, once it is evaluated.</p>"));
  export_button_->setEnabled(false);
  status_->setText(tr("%1: %2 walks").arg(QFileInfo(path).fileName()).arg(walks_.size()));
  Q_EMIT opened();
  if (last_options_) start_evaluation();
}

// "All groups", then each group in the set's order with its count (the dataset named where two
// datasets share a group's name).
void WalkSetPanel::fill_group_filter() {
  std::vector<const WalkEntry*> firsts;
  std::map<QString, std::size_t> counts;
  std::map<QString, std::size_t> datasets_of_name;
  for (const WalkEntry& w : walks_) {
    if (counts[group_key(w)]++ == 0) {
      firsts.push_back(&w);
      ++datasets_of_name[QString::fromStdString(w.group)];
    }
  }
  const QSignalBlocker quiet(group_filter_);
  group_filter_->clear();
  group_filter_->addItem(tr("All groups (%1 walks)").arg(walks_.size()), QString());
  for (const WalkEntry* w : firsts) {
    const QString group = QString::fromStdString(w->group);
    const QString name = datasets_of_name[group] > 1 ? QString::fromStdString(w->dataset) + QStringLiteral(" / ") + group : group;
    group_filter_->addItem(tr("%1 (%2)").arg(name).arg(counts[group_key(*w)]), group_key(*w));
  }
  group_filter_->setEnabled(firsts.size() > 1);
  rows_shown_->setFilterRegularExpression(QRegularExpression());
}

// Each column as wide as its widest text (the header's or a cell's), measured with the font alone.
void WalkSetPanel::fit_columns() {
  const QFontMetrics cells(table_->font()), header(table_->horizontalHeader()->font());
  const int padding = 2 * table_->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, table_) + 12;
  for (int c = 0; c < model_->columnCount(); ++c) {
    int width = header.horizontalAdvance(model_->headerData(c, Qt::Horizontal).toString()) + padding + 16;  // and the sort arrow
    QString widest;
    for (int r = 0; r < model_->rowCount(); ++r) {
      const QString text = model_->index(r, c).data().toString();
      if (text.size() > widest.size()) widest = text;
    }
    width = std::max(width, cells.horizontalAdvance(widest) + padding);
    table_->horizontalHeader()->resizeSection(c, width);
  }
}

void WalkSetPanel::evaluate(const AnalysisOptions& options) {
  last_options_ = options;
  if (!finding_ && !walks_.empty()) start_evaluation();
}

// Stops the running evaluation (without waiting: its walk finishes on the worker) and its drawing.
void WalkSetPanel::drop_evaluation() {
  cancel();
  ++run_;
  running_ = drawing_ = false;
  progress_->setVisible(false);
  cancel_button_->setVisible(false);
}

void WalkSetPanel::start_evaluation() {
  drop_evaluation();
  const std::uint64_t run = run_;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  done_ = std::make_shared<std::atomic<std::size_t>>(0);
  running_ = true;
  progress_->setRange(0, static_cast<int>(walks_.size()));
  progress_->setValue(0);
  progress_->setVisible(true);
  cancel_button_->setVisible(true);
  status_->setText(tr("%1: evaluating %2 walks…").arg(QFileInfo(path_).fileName()).arg(walks_.size()));
  WalkSetRun job{walks_, brought_, methods_, *last_options_, std::max(1u, std::thread::hardware_concurrency()),
                 mpf_seeds_->value(), cancel_, done_};
  auto* watcher = new QFutureWatcher<EvaluatedWalkSet>(this);
  connect(watcher, &QFutureWatcher<EvaluatedWalkSet>::finished, this, [this, watcher, run] {
    watcher->deleteLater();
    if (run == run_) take_evaluation(watcher->future().takeResult());
  });
  watcher->setFuture(QtConcurrent::run(&pool_, [job = std::move(job)] { return evaluate_walk_set_run(job); }));
}

void WalkSetPanel::cancel() {
  if (cancel_) cancel_->store(true);
}

bool WalkSetPanel::busy() const { return finding_ || running_ || drawing_; }

// The table and the tables at once; the figures one dataset at a time, so that the window repaints
// between them.
void WalkSetPanel::take_evaluation(EvaluatedWalkSet evaluated) {
  running_ = false;
  progress_->setVisible(false);
  cancel_button_->setVisible(false);
  if (evaluated.result.cancelled) {
    status_->setText(tr("%1: evaluation cancelled").arg(QFileInfo(path_).fileName()));
    return;
  }
  result_ = std::move(evaluated.result);
  figures_ = std::move(evaluated.figures);
  summary_md_ = std::move(evaluated.summary_md);
  tables_html_ = std::move(evaluated.tables_html);
  model_->set_rows(std::move(evaluated.rows));
  fit_columns();
  std::size_t failed = 0;
  for (const WalkScore& s : result_->scores.front()) failed += s.ok ? 0 : 1;
  status_->setText(tr("%1: %2 walks evaluated%3").arg(QFileInfo(path_).fileName())
                       .arg(walks_.size() - failed)
                       .arg(failed ? tr(", %1 failed (hover the row)").arg(failed) : QString()));
  figure_specs_ = set_figure_specs(figures_, walks_);
  set_page_->clear_figures();
  set_page_->show_page(tables_html_);
  export_button_->setEnabled(true);
  drawing_ = true;
  QTimer::singleShot(0, this, [this, run = run_] { draw_figures(run, 0); });
}

// The report's figures one at a time, each in its own turn of the event loop; the page once all are drawn.
void WalkSetPanel::draw_figures(std::uint64_t run, std::size_t figure) {
  if (run != run_) return;  // another set or evaluation since
  if (figure < figure_specs_.size()) {
    const SetFigureSpec& spec = figure_specs_[figure];
    set_page_->add_figure(spec.name, draw_set_figure(spec, figures_, walks_, result_->scores.front(), methods_));
    QTimer::singleShot(0, this, [this, run, figure] { draw_figures(run, figure + 1); });
    return;
  }
  set_page_->show_page(tables_html_);
  drawing_ = false;
  Q_EMIT evaluated();
}

void WalkSetPanel::export_report(const QString& folder) const {
  if (!result_) throw std::runtime_error("the walk set has not been evaluated yet");
  const std::string dir = folder.toStdString();
  write_file_atomically(dir + "/walks.csv", walks_csv(walks_, result_->scores.front(), methods_));
  write_file_atomically(dir + "/summary.md", summary_md_);
  WalkSetReport r;
  r.title = tr("Headway: %1 walks").arg(walks_.size());
  r.provenance = tr("Walk set %1, evaluated in the desktop application with its current parameters").arg(path_);
  r.walks = walks_;
  r.scores = result_->scores.front();
  r.methods = methods_;
  r.figures = figures_;
  r.tables_md = QString::fromStdString(summary_md_);
  write_walk_set_report(dir, r);
}

}  // namespace headway::widgets
