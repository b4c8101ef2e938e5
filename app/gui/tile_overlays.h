// What each camera tile shows of the document: its labels, the guidance's
// predictions for the unlabelled markers (and auto-labelling's doubtful
// proposals among them), the next-best click, and for the current marker the
// epipolar curves from its labels in other cameras and its triangulated
// reprojection.
#pragma once

#include <optional>
#include <vector>

#include "app/gui/workbench_document.h"
#include "core/labelling/next_best_click.h"
#include "widgets/tile_overlay.h"

namespace chiro::gui {

// One overlay per camera. What the tiles share (the current marker's labels
// and its triangulation, the marker names) is computed once. next_click, where
// given, is drawn in its camera's tile.
std::vector<widgets::TileOverlay> BuildTileOverlays(const WorkbenchDocument& document,
                                                    const widgets::OverlayVisibility& show,
                                                    const std::optional<labelling::ClickSuggestion>& next_click);

// next_click's hint for that camera's tile: none unless it is in that camera.
std::optional<widgets::ClickHint> ClickHintIn(const WorkbenchDocument& document,
                                              const std::optional<labelling::ClickSuggestion>& next_click, int camera);

QColor MarkerColour(const kinematics::Skeleton& skeleton, int marker);

}  // namespace chiro::gui
