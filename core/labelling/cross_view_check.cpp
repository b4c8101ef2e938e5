#include "core/labelling/cross_view_check.h"

#include <algorithm>
#include <limits>

#include "core/math/confidence_ellipse.h"

namespace chiro::labelling {
namespace {

// Few views: every proposal judged by a point from the others.
constexpr size_t kLeaveOneOutViews = 5;

std::vector<camera::PixelObservation> Views(const std::vector<camera::PixelObservation>& labels,
                                            const std::vector<Proposal*>& active, const Proposal* without) {
  std::vector<camera::PixelObservation> views = labels;
  for (const Proposal* p : active)
    if (p != without) views.push_back({p->camera.value, p->px});
  return views;
}

// The proposal's distance from the point the other views see; negative when they see none.
double LeaveOneOutResidual(const std::vector<camera::Camera>& cameras,
                           const std::vector<camera::PixelObservation>& labels, const std::vector<Proposal*>& active,
                           const Proposal* judged) {
  const camera::TriangulatedPoint point = camera::Triangulate(cameras, Views(labels, active, judged));
  const camera::Camera& camera = cameras[static_cast<size_t>(judged->camera.value)];
  if (!point.valid || camera.Depth(point.x_in_world) <= 0) return -1;
  return (camera.Project(point.x_in_world) - judged->px).norm();
}

void MarkOutlier(Proposal& p, double residual_px, double limit_px) {
  p.status = ProposalStatus::kDoubtful;
  p.reason = ProposalReason::kCrossViewOutlier;
  p.cross_view_px = residual_px;
  p.confidence *= std::min(1.0, (limit_px * limit_px) / (residual_px * residual_px));
}

// The largest reprojection error of a point from these views; infinite when they give none.
double WorstResidual(const std::vector<camera::Camera>& cameras, const std::vector<camera::PixelObservation>& views) {
  const camera::TriangulatedPoint point = camera::Triangulate(cameras, views);
  if (!point.valid) return std::numeric_limits<double>::infinity();
  double worst = 0;
  for (const Eigen::Vector2d& e : point.reprojection_errors_px) worst = std::max(worst, e.norm());
  return worst;
}

// Few views: the proposals without which the rest agree, and which lie beyond the limit from the rest's point. One
// of them is the outlier; several are an ambiguity (with three views an error along an epipolar line can be
// blamed on either end).
std::vector<std::pair<Proposal*, double>> Culprits(const std::vector<camera::Camera>& cameras,
                                                   const std::vector<camera::PixelObservation>& labels,
                                                   const std::vector<Proposal*>& active, double limit_px) {
  std::vector<std::pair<Proposal*, double>> culprits;
  for (Proposal* p : active) {
    if (WorstResidual(cameras, Views(labels, active, p)) > limit_px) continue;
    const double r = LeaveOneOutResidual(cameras, labels, active, p);
    if (r > limit_px) culprits.emplace_back(p, r);
  }
  return culprits;
}

// Many views: the worst residual of the point from all of them, judged by the point from the others.
std::pair<Proposal*, double> WorstOfMany(const std::vector<camera::Camera>& cameras,
                                         const std::vector<camera::PixelObservation>& labels,
                                         const std::vector<Proposal*>& active, const camera::TriangulatedPoint& all) {
  Proposal* worst = nullptr;
  double largest = -1;
  for (size_t i = 0; i < active.size(); ++i) {  // proposals follow the labels in the views, in order
    const double r = all.reprojection_errors_px[labels.size() + i].norm();
    if (r > largest) largest = r, worst = active[i];
  }
  return {worst, worst ? LeaveOneOutResidual(cameras, labels, active, worst) : -1};
}

}  // namespace

void CheckAcrossViews(const std::vector<camera::Camera>& cameras, const std::vector<camera::PixelObservation>& labels,
                      const std::vector<Proposal*>& proposals, const AutoLabelOptions& options) {
  const double limit_px =
      std::sqrt(math::ChiSquareTwoDof(options.cross_view_probability)) * options.cross_view_noise_px;
  std::vector<Proposal*> active = proposals;
  while (!active.empty() && labels.size() + active.size() >= 2) {
    const camera::TriangulatedPoint all = camera::Triangulate(cameras, Views(labels, active, nullptr));
    if (!all.valid) return;
    for (size_t i = 0; i < active.size(); ++i)
      active[i]->cross_view_px = all.reprojection_errors_px[labels.size() + i].norm();
    if (labels.size() + active.size() == 2) {
      // Two views: the residuals of their own point, which is the closest both can agree on.
      const double disagreement = std::sqrt(all.ssr_px2);
      if (disagreement > limit_px)
        for (Proposal* p : active) MarkOutlier(*p, disagreement, limit_px);
      return;
    }
    double largest = 0;
    for (const Eigen::Vector2d& e : all.reprojection_errors_px) largest = std::max(largest, e.norm());
    if (largest <= limit_px) return;
    std::pair<Proposal*, double> outlier{nullptr, 0};
    if (labels.size() + active.size() <= kLeaveOneOutViews) {
      const std::vector<std::pair<Proposal*, double>> culprits = Culprits(cameras, labels, active, limit_px);
      if (culprits.size() != 1) {  // no single view to blame: none of them is trusted
        for (Proposal* p : active) MarkOutlier(*p, p->cross_view_px, limit_px);
        return;
      }
      outlier = culprits[0];
    } else {
      outlier = WorstOfMany(cameras, labels, active, all);
      if (!outlier.first || outlier.second <= limit_px) return;
    }
    MarkOutlier(*outlier.first, outlier.second, limit_px);
    active.erase(std::find(active.begin(), active.end(), outlier.first));
  }
}

}  // namespace chiro::labelling
