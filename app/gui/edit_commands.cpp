// SPDX-License-Identifier: GPL-3.0-or-later
#include "edit_commands.hpp"

#include "session.hpp"

namespace headway::gui {

ProjectEditCommand::ProjectEditCommand(Session* s, Project before, Project after, const QString& text)
    : session_(s), before_(std::move(before)), after_(std::move(after)) {
  setText(text);
}

void ProjectEditCommand::undo() {
  session_->project_for_edit() = before_;
  session_->project_edited();
}

void ProjectEditCommand::redo() {
  session_->project_for_edit() = after_;
  session_->project_edited();
}

MoveCorridorEndCommand::MoveCorridorEndCommand(Session* s, Project before, Project after, int drag_id)
    : ProjectEditCommand(s, std::move(before), std::move(after), QObject::tr("Move corridor end")), drag_id_(drag_id) {}

bool MoveCorridorEndCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const MoveCorridorEndCommand*>(other);
  if (!o || o->drag_id_ != drag_id_) return false;
  after_ = o->after_;  // keep our `before`: undo returns to where the drag began
  return true;
}

}  // namespace headway::gui
