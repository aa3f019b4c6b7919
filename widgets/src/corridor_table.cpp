// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/corridor_table.hpp"

#include <QHeaderView>
#include <cmath>

#include "headway/io/file_output.hpp"

namespace headway::widgets {

CorridorTable::CorridorTable(QWidget* parent) : QTableWidget(0, 4, parent) {
  setHorizontalHeaderLabels({tr("Corridor"), tr("From (m)"), tr("To (m)"), tr("Direction (°)")});
  horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  verticalHeader()->setVisible(false);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setSelectionMode(QAbstractItemView::SingleSelection);
  connect(this, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (filling_ || item->column() != 3) return;
    bool ok = false;
    const double d = item->text().toDouble(&ok);
    if (ok && std::isfinite(d)) Q_EMIT directionEdited(item->row(), d);
  });
  connect(this, &QTableWidget::itemSelectionChanged, this, [this] {
    if (filling_) return;
    const auto rows = selectionModel()->selectedRows();
    Q_EMIT corridorSelected(rows.isEmpty() ? -1 : rows.front().row());
  });
}

void CorridorTable::show_plan(const std::optional<Plan>& plan) {
  filling_ = true;
  const int selected = currentRow();
  setRowCount(plan ? static_cast<int>(plan->corridors.size()) : 0);
  for (int r = 0; plan && r < rowCount(); ++r) {
    const Corridor& c = plan->corridors[static_cast<std::size_t>(r)];
    auto cell = [&](int col, const QString& text, bool editable) {
      auto* item = new QTableWidgetItem(text);
      if (!editable) item->setFlags(item->flags() & ~Qt::ItemIsEditable);
      setItem(r, col, item);
    };
    cell(0, c.name.empty() ? tr("corridor %1").arg(r + 1) : QString::fromStdString(c.name), false);
    cell(1, QStringLiteral("%1, %2").arg(c.x0_m, 0, 'f', 2).arg(c.y0_m, 0, 'f', 2), false);
    cell(2, QStringLiteral("%1, %2").arg(c.x1_m, 0, 'f', 2).arg(c.y1_m, 0, 'f', 2), false);
    cell(3, QString::number(azimuth_for_output(c.direction_deg(), 2), 'f', 2), true);
  }
  if (selected >= 0 && selected < rowCount()) selectRow(selected);
  filling_ = false;
}

void CorridorTable::select_corridor(int index) {
  filling_ = true;
  if (index < 0) clearSelection();
  else selectRow(index);
  filling_ = false;
}

}  // namespace headway::widgets
