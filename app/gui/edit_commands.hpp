// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Every edit of a project is a QUndoCommand; moving a corridor's end merges the moves of one drag.
#include <QUndoCommand>

#include "headway/pipeline/project.hpp"

namespace headway::gui {

class Session;

/// Replaces the whole project state with `after` (and back with `before` on undo). Used for
/// corridor additions, deletions, direction edits, plan and option changes: simple and exact.
class ProjectEditCommand : public QUndoCommand {
 public:
  ProjectEditCommand(Session* s, Project before, Project after, const QString& text);
  void undo() override;
  void redo() override;

 protected:
  Session* session_;
  Project before_, after_;
};

/// Moving one end of a corridor; consecutive moves of the same drag merge into one step.
class MoveCorridorEndCommand : public ProjectEditCommand {
 public:
  MoveCorridorEndCommand(Session* s, Project before, Project after, int drag_id);
  int id() const override { return 1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  int drag_id_;
};

}  // namespace headway::gui
