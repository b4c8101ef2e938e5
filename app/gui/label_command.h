// One label edit as an undo command: the label before and after (nullopt: none),
// each with its Mahalanobis-gate flag, so that redo brings the flag back too.
// A drag is one command (the tile reports it on release).
#pragma once

#include <QUndoCommand>
#include <optional>

#include "app/gui/workbench_document.h"

namespace chiro::gui {

class LabelCommand : public QUndoCommand {
 public:
  struct State {
    std::optional<session::Label> label;
    bool flagged = false;
  };
  LabelCommand(WorkbenchDocument* document, LabelKey key, State before, State after, const QString& text,
               QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;

 private:
  WorkbenchDocument* document_;
  LabelKey key_;
  State before_, after_;
};

}  // namespace chiro::gui
