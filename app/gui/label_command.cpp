#include "app/gui/label_command.h"

namespace chiro::gui {

LabelCommand::LabelCommand(WorkbenchDocument* document, LabelKey key, State before, State after, const QString& text,
                           QUndoCommand* parent)
    : QUndoCommand(text, parent),
      document_(document),
      key_(key),
      before_(std::move(before)),
      after_(std::move(after)) {}

// Undo and redo show the frame they change, so the person sees what happened.
void LabelCommand::redo() {
  document_->SetFrame(key_.frame.value);
  document_->ApplyLabel(key_, after_.label, after_.flagged);
}

void LabelCommand::undo() {
  document_->SetFrame(key_.frame.value);
  document_->ApplyLabel(key_, before_.label, before_.flagged);
}

FrameLabelsCommand::FrameLabelsCommand(WorkbenchDocument* document, int frame, Edits before, Edits after,
                                       const QString& text)
    : QUndoCommand(text), document_(document), frame_(frame), before_(std::move(before)), after_(std::move(after)) {}

void FrameLabelsCommand::redo() {
  document_->SetFrame(frame_);
  document_->ApplyFrameLabels(after_);
}

void FrameLabelsCommand::undo() {
  document_->SetFrame(frame_);
  document_->ApplyFrameLabels(before_);
}

}  // namespace chiro::gui
