// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/walk_set_panel.hpp"

#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QTextBrowser>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <cmath>
#include <thread>

#include "headway/evaluation/set_tables.hpp"
#include "headway/io/file_output.hpp"
#include "headway/io/find_recordings.hpp"
#include "headway/widgets/method_style.hpp"
#include "headway/widgets/walk_set_plots.hpp"
#include "headway/widgets/walk_set_report.hpp"

namespace headway::widgets {
namespace {

const std::vector<Method> kAll(std::begin(kMethods), std::end(kMethods));

// A numeric cell that sorts by its value.
QTableWidgetItem* number_item(double v, int decimals) {
  auto* item = new QTableWidgetItem;
  if (std::isnan(v)) {
    item->setText(QStringLiteral("–"));
    item->setData(Qt::UserRole, 1e300);
  } else {
    item->setData(Qt::DisplayRole, std::round(v * std::pow(10.0, decimals)) / std::pow(10.0, decimals));
  }
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

// From best (green) to worst (red) among a row's methods.
QColor rank_color(double rank) {
  const double t = std::clamp(rank, 0.0, 1.0);
  return QColor::fromHsvF(static_cast<float>((1.0 - t) * 0.33), 0.35f, 1.0f);
}

enum Column { kDataset, kGroup, kWalk, kSteps, kFirstMethod };

}  // namespace

WalkSetPanel::WalkSetPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(build_status_bar());
  layout->addWidget(build_tabs(), 1);
  connect_evaluation();
  connect_controls();
}

// The status line, MPF's seeds, the progress, cancel and export.
QHBoxLayout* WalkSetPanel::build_status_bar() {
  auto* bar = new QHBoxLayout;
  status_ = new QLabel(tr("No walk set: File › Open walk set"), this);
  status_->setWordWrap(true);
  progress_ = new QProgressBar(this);
  progress_->setVisible(false);
  progress_->setMaximumWidth(160);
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
  bar->addWidget(mpf_seeds_);
  bar->addWidget(progress_);
  bar->addWidget(cancel_button_);
  bar->addWidget(export_button_);
  return bar;
}

// The tabs: the walks' table (sortable, one column per method) and the set's error CDF and summary.
QTabWidget* WalkSetPanel::build_tabs() {
  tabs_ = new QTabWidget(this);
  table_ = new QTableWidget(this);
  table_->setColumnCount(kFirstMethod + static_cast<int>(kMethodCount));
  QStringList headers{tr("dataset"), tr("group"), tr("walk"), tr("steps")};
  for (Method m : kMethods) headers << tr("%1 (m)").arg(QString::fromLatin1(to_string(m)).toUpper());
  table_->setHorizontalHeaderLabels(headers);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSortingEnabled(true);
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  tabs_->addTab(table_, tr("Walks"));
  auto* set_tab = new QWidget(this);
  auto* set_layout = new QVBoxLayout(set_tab);
  cdf_ = new ErrorCdfPlot(set_tab);
  cdf_->setMinimumHeight(220);
  summary_ = new QTextBrowser(set_tab);
  set_layout->addWidget(cdf_, 3);
  set_layout->addWidget(summary_, 2);
  tabs_->addTab(set_tab, tr("Set"));
  return tabs_;
}

// The evaluation's end (its result shown, or its cancellation) and cancel.
void WalkSetPanel::connect_evaluation() {
  watcher_ = new QFutureWatcher<WalkSetResult>(this);
  connect(watcher_, &QFutureWatcher<WalkSetResult>::finished, this, [this] {
    progress_->setVisible(false);
    cancel_button_->setVisible(false);
    WalkSetResult r = watcher_->result();
    if (r.cancelled) {
      status_->setText(tr("Evaluation cancelled"));
      return;
    }
    result_ = std::move(r);
    show_result();
    Q_EMIT evaluated();
  });
  connect(cancel_button_, &QPushButton::clicked, this, &WalkSetPanel::cancel);
}

// MPF's seeds re-evaluate, export writes the report, a double click opens a walk, a timer shows progress.
void WalkSetPanel::connect_controls() {
  connect(mpf_seeds_, &QSpinBox::valueChanged, this, [this] {
    if (last_options_ && !walks_.empty()) evaluate(*last_options_);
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
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
    const QTableWidgetItem* item = table_->item(row, kWalk);
    if (!item) return;
    const auto index = item->data(Qt::UserRole).toULongLong();
    if (index < walks_.size()) Q_EMIT openWalk(walks_[index]);
  });
  auto* timer = new QTimer(this);  // progress from the workers' counter
  connect(timer, &QTimer::timeout, this, [this] {
    if (done_ && progress_->isVisible()) progress_->setValue(static_cast<int>(done_->load()));
  });
  timer->start(100);
}

WalkSetPanel::~WalkSetPanel() {
  cancel();
  watcher_->waitForFinished();
}

void WalkSetPanel::open_set(const QString& path) {
  const std::string p = path.toStdString();
  std::vector<WalkEntry> walks;
  if (QFileInfo(path).isDir() && !is_recording(p)) {
    walks = walks_in_folder(p, find_recordings(p));
    if (walks.empty()) throw InputError(p, 0, "no recordings found in this folder");
  } else {
    walks = read_walk_manifest(p);
  }
  cancel();
  watcher_->waitForFinished();
  walks_ = std::move(walks);
  path_ = path;
  result_.reset();
  figures_.clear();
  fill_table();
  status_->setText(tr("%1: %2 walks").arg(QFileInfo(path).fileName()).arg(walks_.size()));
}

void WalkSetPanel::evaluate(const AnalysisOptions& options) {
  last_options_ = options;
  if (walks_.empty()) return;
  cancel();
  watcher_->waitForFinished();
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  done_ = std::make_shared<std::atomic<std::size_t>>(0);
  progress_->setRange(0, static_cast<int>(walks_.size()));
  progress_->setValue(0);
  progress_->setVisible(true);
  cancel_button_->setVisible(true);
  status_->setText(tr("Evaluating %1 walks…").arg(walks_.size()));
  auto walks = walks_;
  auto cancel = cancel_;
  auto done = done_;
  const unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  const int seeds = mpf_seeds_->value();
  watcher_->setFuture(QtConcurrent::run([walks, options, cancel, done, jobs, seeds] {
    WalkSetProgress p;
    p.cancel = cancel.get();
    p.walk_done = [done](std::size_t n, std::size_t, const WalkEntry&) { done->store(n); };
    return evaluate_walk_set(walks, {options}, jobs, p, true, seeds);
  }));
}

void WalkSetPanel::cancel() {
  if (cancel_) cancel_->store(true);
}

bool WalkSetPanel::busy() const { return watcher_->isRunning(); }

void WalkSetPanel::fill_table() {
  table_->setSortingEnabled(false);
  table_->setRowCount(static_cast<int>(walks_.size()));
  for (std::size_t w = 0; w < walks_.size(); ++w) {
    const WalkEntry& e = walks_[w];
    const int row = static_cast<int>(w);
    table_->setItem(row, kDataset, new QTableWidgetItem(QString::fromStdString(e.dataset)));
    table_->setItem(row, kGroup, new QTableWidgetItem(QString::fromStdString(e.group)));
    auto* name = new QTableWidgetItem(QString::fromStdString(e.name));
    name->setData(Qt::UserRole, static_cast<qulonglong>(w));
    name->setToolTip(QString::fromStdString(e.recording));
    table_->setItem(row, kWalk, name);
    const WalkScore* s = result_ ? &result_->scores[0][w] : nullptr;
    table_->setItem(row, kSteps, s && s->ok ? number_item(static_cast<double>(s->steps), 0) : new QTableWidgetItem);
    std::vector<double> means;
    for (Method m : kMethods) means.push_back(s && s->ok ? s->mean_m(m) : std::nan(""));
    std::vector<double> sorted;
    for (double v : means) {
      if (!std::isnan(v)) sorted.push_back(v);
    }
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t k = 0; k < kMethodCount; ++k) {
      QTableWidgetItem* item = number_item(means[k], 2);
      if (!std::isnan(means[k]) && sorted.size() > 1) {
        const auto rank = std::lower_bound(sorted.begin(), sorted.end(), means[k]) - sorted.begin();
        item->setBackground(rank_color(static_cast<double>(rank) / static_cast<double>(sorted.size() - 1)));
      }
      if (s && !s->ok) item->setToolTip(QString::fromStdString(s->error));
      table_->setItem(row, kFirstMethod + static_cast<int>(k), item);
    }
    if (s && !s->ok) table_->item(row, kWalk)->setForeground(QColor(170, 0, 0));
  }
  table_->setSortingEnabled(true);
}

void WalkSetPanel::show_result() {
  figures_ = summarise_walk_set(walks_, result_->scores[0], kAll, Method::ghd);
  fill_table();
  std::size_t failed = 0;
  for (const WalkScore& s : result_->scores[0]) failed += s.ok ? 0 : 1;
  status_->setText(tr("%1: %2 walks evaluated%3").arg(QFileInfo(path_).fileName())
                       .arg(walks_.size() - failed)
                       .arg(failed ? tr(", %1 failed (hover the row)").arg(failed) : QString()));
  if (!figures_.empty()) cdf_->show_figures(figures_.size() > 1 ? figures_.back() : figures_.front());
  cdf_->replot();
  summary_->setHtml(markdown_tables_to_html(QString::fromStdString(
      with_mpf_seeds_note(summary_md(figures_, Method::ghd, "Walk set"), result_->mpf_seeds, result_->mpf_first_seed))));
  export_button_->setEnabled(true);
}

void WalkSetPanel::export_report(const QString& folder) const {
  if (!result_) throw std::runtime_error("the walk set has not been evaluated yet");
  const std::string dir = folder.toStdString();
  const std::string md = with_mpf_seeds_note(summary_md(figures_, Method::ghd, "Walk set: " + std::to_string(walks_.size()) + " walks"),
                                             result_->mpf_seeds, result_->mpf_first_seed);
  write_file_atomically(dir + "/walks.csv", walks_csv(walks_, result_->scores[0], kAll));
  write_file_atomically(dir + "/summary.md", md);
  WalkSetReport r;
  r.title = tr("Headway: %1 walks").arg(walks_.size());
  r.provenance = tr("Walk set %1, evaluated in the desktop application with its current parameters").arg(path_);
  r.walks = walks_;
  r.scores = result_->scores[0];
  r.methods = kAll;
  r.figures = figures_;
  r.tables_md = QString::fromStdString(md);
  write_walk_set_report(dir, r);
}

}  // namespace headway::widgets
