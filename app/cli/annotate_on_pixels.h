// chiro bench annotate --video: the flight rendered as every camera's frames, for the simulated annotator's
// auto-labelling, and the figures of what it proposed.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <vector>

#include "core/camera/camera.h"
#include "core/kinematics/skeleton.h"
#include "core/labelling/simulated_annotator.h"
#include "core/synth/flight.h"
#include "core/synth/flight_video.h"

namespace chiro::cli {

// Renders frame f of every camera on demand (the cameras in parallel), as the workbench's cache would hold them
// decoded. Keeps references: the arguments must outlive the function.
std::function<std::vector<cv::Mat>(int frame)> RenderedFrames(const kinematics::Skeleton& bat,
                                                              const synth::Flight& flight, double fps,
                                                              const std::vector<camera::Camera>& cameras,
                                                              const synth::VideoRenderOptions& render);

// The JSON "auto" object: proposals, doubtful, wrong, wrong_share, wrong_unflagged, and the auto-labelling time.
nlohmann::json AutoFigures(const labelling::AutoLabelTally& tally);

}  // namespace chiro::cli
