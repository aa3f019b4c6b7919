// SPDX-License-Identifier: GPL-3.0-or-later
#include "walk_set_table_model.hpp"

#include <QColor>
#include <algorithm>
#include <cmath>
#include <limits>

#include "headway/pipeline/method_registry.hpp"

namespace headway::widgets {
namespace {

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

// From best (green) to worst (red) among a row's methods.
QColor rank_color(double rank) {
  const double t = std::clamp(rank, 0.0, 1.0);
  return QColor::fromHsvF(static_cast<float>((1.0 - t) * 0.33), 0.35f, 1.0f);
}

}  // namespace

std::vector<WalkRow> walk_rows(const std::vector<WalkScore>& scores, const std::vector<Method>& methods) {
  std::vector<WalkRow> rows(scores.size());
  for (std::size_t w = 0; w < scores.size(); ++w) {
    const WalkScore& s = scores[w];
    WalkRow& r = rows[w];
    r.scored = true;
    r.ok = s.ok;
    r.error = s.error;
    r.steps = s.steps;
    std::vector<double> sorted;
    r.mean_m.assign(methods.size(), kNoValue);
    r.rank.assign(methods.size(), kNoValue);
    for (std::size_t k = 0; k < methods.size(); ++k) {
      if (s.ok) r.mean_m[k] = s.mean_m(methods[k]);
      if (!std::isnan(r.mean_m[k])) sorted.push_back(r.mean_m[k]);
    }
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t k = 0; k < methods.size(); ++k) {
      if (std::isnan(r.mean_m[k]) || sorted.size() < 2) continue;
      const auto below = std::lower_bound(sorted.begin(), sorted.end(), r.mean_m[k]) - sorted.begin();
      r.rank[k] = static_cast<double>(below) / static_cast<double>(sorted.size() - 1);
    }
  }
  return rows;
}

QString group_key(const WalkEntry& walk) {
  return QString::fromStdString(walk.dataset) + QChar(0x1f) + QString::fromStdString(walk.group);
}

void WalkSetTableModel::set_walks(const std::vector<WalkEntry>& walks, const std::vector<Method>& methods) {
  beginResetModel();
  methods_ = methods;
  names_.clear();
  names_.reserve(walks.size());
  for (const WalkEntry& w : walks) {
    names_.push_back({QString::fromStdString(w.dataset), QString::fromStdString(w.group), QString::fromStdString(w.name),
                      QString::fromStdString(w.recording), group_key(w)});
  }
  rows_.clear();
  endResetModel();
}

void WalkSetTableModel::set_rows(std::vector<WalkRow> rows) {
  rows_ = std::move(rows);
  rows_.resize(std::min(rows_.size(), names_.size()));
  for (WalkRow& r : rows_) {  // rows of the set's methods, whatever they were computed for
    r.mean_m.resize(methods_.size(), kNoValue);
    r.rank.resize(methods_.size(), kNoValue);
  }
  if (!names_.empty()) Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
}

int WalkSetTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(names_.size());
}

int WalkSetTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kFirstMethod + static_cast<int>(methods_.size());
}

QVariant WalkSetTableModel::display(std::size_t walk, int column) const {
  const Names& n = names_[walk];
  if (column == kDataset) return n.dataset;
  if (column == kGroup) return n.group;
  if (column == kWalk) return n.walk;
  if (walk >= rows_.size() || !rows_[walk].ok) return QString();
  const WalkRow& r = rows_[walk];
  if (column == kSteps) return QString::number(r.steps);
  const double v = r.mean_m[static_cast<std::size_t>(column - kFirstMethod)];
  return std::isnan(v) ? QStringLiteral("–") : QString::number(v, 'f', kMeanDecimals);
}

// Numbers by their value, a cell without one after every value (ascending); names by their text.
QVariant WalkSetTableModel::sort_value(std::size_t walk, int column) const {
  if (column < kSteps) return display(walk, column);
  const double none = std::numeric_limits<double>::infinity();
  if (walk >= rows_.size() || !rows_[walk].ok) return none;
  const WalkRow& r = rows_[walk];
  if (column == kSteps) return static_cast<double>(r.steps);
  const double v = r.mean_m[static_cast<std::size_t>(column - kFirstMethod)];
  return std::isnan(v) ? none : v;
}

QVariant WalkSetTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const auto walk = static_cast<std::size_t>(index.row());
  const int column = index.column();
  const WalkRow* r = walk < rows_.size() ? &rows_[walk] : nullptr;
  switch (role) {
    case Qt::DisplayRole: return display(walk, column);
    case kSortRole: return sort_value(walk, column);
    case kWalkIndexRole: return static_cast<qulonglong>(walk);
    case kGroupKeyRole: return names_[walk].group_key;
    case Qt::TextAlignmentRole:
      return column >= kSteps ? QVariant(Qt::AlignRight | Qt::AlignVCenter) : QVariant(Qt::AlignLeft | Qt::AlignVCenter);
    case Qt::ToolTipRole:
      if (r && !r->ok) return QString::fromStdString(r->error);
      return column == kWalk ? QVariant(names_[walk].recording) : QVariant();
    case Qt::ForegroundRole:
      return r && !r->ok && column == kWalk ? QVariant(QColor(170, 0, 0)) : QVariant();
    case Qt::BackgroundRole:
      if (!r || column < kFirstMethod || std::isnan(r->rank[static_cast<std::size_t>(column - kFirstMethod)])) return {};
      return rank_color(r->rank[static_cast<std::size_t>(column - kFirstMethod)]);
    default: return {};
  }
}

QVariant WalkSetTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return QAbstractTableModel::headerData(section, orientation, role);
  switch (section) {
    case kDataset: return tr("dataset");
    case kGroup: return tr("group");
    case kWalk: return tr("walk");
    case kSteps: return tr("steps");
    default: break;
  }
  const auto k = static_cast<std::size_t>(section - kFirstMethod);
  if (k >= methods_.size()) return {};
  const QString name = QString::fromUtf8(to_string(methods_[k]));
  return tr("%1 (m)").arg(is_brought(methods_[k]) ? name : name.toUpper());  // a brought name as its owner spells it
}

}  // namespace headway::widgets
