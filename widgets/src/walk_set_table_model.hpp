// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The Walks panel's table as a model: one row per walk of the set (its dataset, group, name, steps
// and every method's mean error), the numbers of a column at the same decimals, sorted by their
// value, each row's methods coloured from best to worst. The view filters it by group through a
// QSortFilterProxyModel on kGroupKeyRole.
#include <QAbstractTableModel>
#include <QString>
#include <string>
#include <vector>

#include "headway/evaluation/walk_set.hpp"

namespace headway::widgets {

/// What the table shows of one walk's score (WalkScore without the errors at each truth point).
struct WalkRow {
  bool scored = false;      ///< the walk has been evaluated
  bool ok = false;
  std::string error;        ///< why the walk failed
  std::size_t steps = 0;
  std::vector<double> mean_m;  ///< per method of the set, in its order; NaN where the method has no error
  /// Among the row's methods with an error, 0 for the best to 1 for the worst; NaN without a rank.
  std::vector<double> rank;
};

/// The rows of a set's scores for its methods (computed where the scores are, off the GUI thread).
std::vector<WalkRow> walk_rows(const std::vector<WalkScore>& scores, const std::vector<Method>& methods);

/// What the group filter matches: the walk's dataset and group.
QString group_key(const WalkEntry& walk);

class WalkSetTableModel : public QAbstractTableModel {
 public:
  enum Column { kDataset, kGroup, kWalk, kSteps, kFirstMethod };
  static constexpr int kSortRole = Qt::UserRole;           ///< the value a column sorts by
  static constexpr int kWalkIndexRole = Qt::UserRole + 1;  ///< the walk's index in the set
  static constexpr int kGroupKeyRole = Qt::UserRole + 2;   ///< group_key of the row's walk
  static constexpr int kMeanDecimals = 2;                  ///< every method column's decimals

  using QAbstractTableModel::QAbstractTableModel;

  /// A new set: its walks, not evaluated yet, and the methods it is scored with (a column each).
  void set_walks(const std::vector<WalkEntry>& walks, const std::vector<Method>& methods);
  /// The set's scores, one row per walk (fewer or none: the walks not evaluated).
  void set_rows(std::vector<WalkRow> rows);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 private:
  QVariant display(std::size_t walk, int column) const;
  QVariant sort_value(std::size_t walk, int column) const;
  struct Names {
    QString dataset, group, walk, recording, group_key;
  };
  std::vector<Names> names_;
  std::vector<Method> methods_;
  std::vector<WalkRow> rows_;
};

}  // namespace headway::widgets
