// One label edit as an undo command: the label before and after (nullopt: none).
// A drag is one command (the tile reports it on release).
#pragma once

#include <QUndoCommand>
#include <optional>

#include "app/gui/workbench_document.h"

namespace chiro::gui {

class LabelCommand : public QUndoCommand {
 public:
  LabelCommand(WorkbenchDocument* document, LabelKey key, std::optional<session::Label> before,
               std::optional<session::Label> after, const QString& text, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;

 private:
  WorkbenchDocument* document_;
  LabelKey key_;
  std::optional<session::Label> before_, after_;
};

}  // namespace chiro::gui
