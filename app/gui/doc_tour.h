// chirotrack --doc-tour DIR: the pictures of docs/tuning-guide.md and
// docs/latent-guide.md, made the way a person makes them: the demo flight
// labelled in every frame (its own folder, built once), two runs over the
// sequence (ISC and CI) compared, a GPDM trained from the ISC run, HMC samples
// drawn and a latent point picked; each view saved as a PNG in DIR.
#pragma once

#include <QString>

namespace chiro::gui {

class MainWindow;

// Returns the process exit code (0: every picture written); says why on stderr.
int RunDocTour(MainWindow& window, const QString& out_dir);

}  // namespace chiro::gui
