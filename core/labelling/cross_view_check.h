// Auto-labelling across views (auto_label.h, step 4): one marker's proposals in every camera against each other.
//
// The marker's labels of the frame (trusted) and its proposals are triangulated; while a proposal's residual
// against the point the other views see exceeds chi-square(cross_view_probability, 2 dof) on cross_view_noise_px,
// the worst is marked doubtful (kCrossViewOutlier) and the rest are triangulated again. With five views or fewer
// (where a bad view pulls the point towards itself, so every residual is large) the outlier is the one view
// without which the rest agree; when no single view is to blame (two bad views, or three views whose error lies
// along an epipolar line), every proposal is doubtful. With more views, the worst residual of the point from all
// of them is judged by the point from the others. Two views that disagree cannot say which is wrong: both
// proposals are doubtful.
#pragma once

#include <vector>

#include "core/camera/camera.h"
#include "core/camera/triangulation.h"
#include "core/labelling/auto_label.h"

namespace chiro::labelling {

// proposals: the marker's proposals with a pixel (kLabelled or kDoubtful), changed in place; labels: the marker's
// labels of this frame in other cameras.
void CheckAcrossViews(const std::vector<camera::Camera>& cameras, const std::vector<camera::PixelObservation>& labels,
                      const std::vector<Proposal*>& proposals, const AutoLabelOptions& options);

}  // namespace chiro::labelling
