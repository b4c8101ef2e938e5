// Builds the demo project (core/demo) in the user's cache folder, once, behind
// a progress dialog with Cancel. CHIRO_DEMO_DIR overrides the folder.
#pragma once

#include <QString>

class QWidget;

namespace chiro::gui {

QString DemoFolder();
// The demo's project path, or an empty string (cancelled, or failed: reported in a message box).
QString EnsureDemoWithProgress(QWidget* parent);

}  // namespace chiro::gui
