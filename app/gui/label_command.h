// One label edit as an undo command: the label before and after (nullopt: none),
// each with its Mahalanobis-gate flag, so that redo brings the flag back too.
// A drag is one command (the tile reports it on release). FrameLabelsCommand
// is many labels of one frame as one step (an auto-labelled frame), applied
// with one refresh of the guidance.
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

class FrameLabelsCommand : public QUndoCommand {
 public:
  using Edits = std::vector<WorkbenchDocument::FrameEdit>;
  FrameLabelsCommand(WorkbenchDocument* document, int frame, Edits before, Edits after, const QString& text);
  void redo() override;
  void undo() override;

 private:
  WorkbenchDocument* document_;
  int frame_;
  Edits before_, after_;
};

}  // namespace chiro::gui
