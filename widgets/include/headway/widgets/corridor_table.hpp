// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The corridors listed beside the map: name, ends, direction. Typing a direction asks to turn the
// corridor about its first end to exactly that direction.
#include <QTableWidget>

#include "headway/plan/plan.hpp"

namespace headway::widgets {

class CorridorTable : public QTableWidget {
  Q_OBJECT
 public:
  explicit CorridorTable(QWidget* parent = nullptr);
  void show_plan(const std::optional<Plan>& plan);
  void select_corridor(int index);  ///< −1: none

 Q_SIGNALS:
  void directionEdited(int corridor, double direction_deg);
  void corridorSelected(int corridor);

 private:
  bool filling_ = false;
};

}  // namespace headway::widgets
