// What each camera tile shows of the document: its labels, the guidance's
// predictions for the unlabelled markers, and for the current marker the
// epipolar curves from its labels in other cameras and its triangulated
// reprojection.
#pragma once

#include "app/gui/workbench_document.h"
#include "widgets/tile_overlay.h"

namespace chiro::gui {

widgets::TileOverlay BuildTileOverlay(const WorkbenchDocument& document, int camera,
                                      const widgets::OverlayVisibility& show);

QColor MarkerColour(const kinematics::Skeleton& skeleton, int marker);

}  // namespace chiro::gui
