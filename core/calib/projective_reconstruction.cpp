#include "core/calib/projective_reconstruction.h"

#include <Eigen/SVD>
#include <algorithm>
#include <random>

#include "core/calib/light_observations.h"
#include "core/calib/projective_ransac.h"

namespace chiro::calib {
namespace {

using camera::Matrix34d;

class Builder {
 public:
  Builder(const LightPoints& points, const ProjectiveOptions& options) : points_(points), options_(options) {
    rng_.seed(options.seed);
    const int n = points.camera_count();
    x_.resize(n);
    threshold_.resize(n);
    for (int c = 0; c < n; ++c) {
      const ImageNormalisation norm = ImageNormalisation::Of(points.sizes[c]);
      threshold_[c] = options.tolerance_px / norm.scale;
      x_[c].resize(points.frame_count());
      for (int f = 0; f < points.frame_count(); ++f) {
        if (points.Seen(c, f)) x_[c][f] = norm.ToNormalised({points.u(c, f), points.v(c, f)});
      }
    }
    result_.cameras.assign(n, std::nullopt);
    result_.points.assign(points.frame_count(), std::nullopt);
    result_.inlier = decltype(result_.inlier)::Zero(n, points.frame_count());
  }

  bool Seed();
  void Grow(const util::CancelToken* cancel);
  void Refine();
  ProjectiveReconstruction Take() { return std::move(result_); }

 private:
  bool Seen(int c, int f) const { return points_.Seen(c, f); }
  bool Registered(int c) const { return result_.cameras[c].has_value(); }
  double Error(int c, int f) const {
    return (ProjectHomogeneous(*result_.cameras[c], *result_.points[f]) - x_[c][f]).norm();
  }
  bool TriangulateFrame(int f, bool inliers_only);
  bool Resect(int c);
  void Whiten();

  const LightPoints& points_;
  const ProjectiveOptions& options_;
  std::mt19937 rng_;
  std::vector<std::vector<Eigen::Vector2d>> x_;  // [camera][frame], normalised
  std::vector<double> threshold_;                // normalised units per camera
  ProjectiveReconstruction result_;
};

bool Builder::Seed() {
  const int n = points_.camera_count();
  std::vector<std::tuple<int, int, int>> pairs;  // shared frames, a, b
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      int shared = 0;
      for (int f = 0; f < points_.frame_count(); ++f) shared += Seen(a, f) && Seen(b, f);
      pairs.emplace_back(shared, a, b);
    }
  }
  std::sort(pairs.rbegin(), pairs.rend());
  FundamentalFit best;
  int best_a = -1, best_b = -1;
  std::vector<int> best_frames;
  for (size_t i = 0; i < std::min<size_t>(5, pairs.size()); ++i) {
    const auto [shared, a, b] = pairs[i];
    Points2 xa, xb;
    std::vector<int> frames;
    for (int f = 0; f < points_.frame_count(); ++f) {
      if (Seen(a, f) && Seen(b, f)) xa.push_back(x_[a][f]), xb.push_back(x_[b][f]), frames.push_back(f);
    }
    const RansacOptions ransac{std::sqrt(threshold_[a] * threshold_[b]), options_.ransac_iterations};
    FundamentalFit fit = RansacFundamental(xa, xb, ransac, rng_);
    if (fit.inlier_count > best.inlier_count) best = std::move(fit), best_a = a, best_b = b, best_frames = frames;
  }
  if (best.inlier_count < std::max(8, options_.min_matches)) return false;
  const auto [P1, P2] = CamerasFromFundamental(best.F);
  result_.cameras[best_a] = P1;
  result_.cameras[best_b] = P2;
  for (size_t i = 0; i < best_frames.size(); ++i) {
    if (!best.inliers[i]) continue;
    const int f = best_frames[i];
    result_.inlier(best_a, f) = result_.inlier(best_b, f) = 1;
    TriangulateFrame(f, true);
  }
  Whiten();
  return true;
}

// Triangulates frame f from its registered views (only those marked inlier when inliers_only), then marks as
// inliers the registered views within tolerance and re-triangulates from them. False (and no point) when fewer
// than two views agree.
bool Builder::TriangulateFrame(int f, bool inliers_only) {
  const auto solve = [&](bool use_inliers) {
    std::vector<Matrix34d> P;
    Points2 x;
    for (int c = 0; c < points_.camera_count(); ++c) {
      if (Registered(c) && Seen(c, f) && (!use_inliers || result_.inlier(c, f))) {
        P.push_back(*result_.cameras[c]), x.push_back(x_[c][f]);
      }
    }
    if (P.size() < 2) return false;
    result_.points[f] = TriangulateLinear(P, x);
    return true;
  };
  if (!solve(inliers_only)) return result_.points[f].reset(), false;
  int agreeing = 0;
  for (int c = 0; c < points_.camera_count(); ++c) {
    if (!Registered(c) || !Seen(c, f)) continue;
    result_.inlier(c, f) = Error(c, f) < threshold_[c];
    agreeing += result_.inlier(c, f);
  }
  if (agreeing < 2 || !solve(true)) {
    result_.points[f].reset();
    result_.inlier.col(f).setZero();
    return false;
  }
  return true;
}

bool Builder::Resect(int c) {
  std::vector<Eigen::Vector4d> X;
  Points2 x;
  std::vector<int> frames;
  for (int f = 0; f < points_.frame_count(); ++f) {
    if (Seen(c, f) && result_.points[f]) X.push_back(*result_.points[f]), x.push_back(x_[c][f]), frames.push_back(f);
  }
  const ResectionFit fit = RansacResection(X, x, {threshold_[c], options_.ransac_iterations}, rng_);
  if (fit.inlier_count < options_.min_matches) return false;
  result_.cameras[c] = fit.P / fit.P.norm();
  for (size_t i = 0; i < frames.size(); ++i) result_.inlier(c, frames[i]) = fit.inliers[i];
  return true;
}

void Builder::Grow(const util::CancelToken* cancel) {
  // A camera that failed is tried again once it sees twice as many reconstructed frames.
  std::vector<int> failed_at(points_.camera_count(), 0);
  while (!(cancel && cancel->cancelled())) {
    int next = -1, next_matches = options_.min_matches - 1;
    for (int c = 0; c < points_.camera_count(); ++c) {
      if (Registered(c)) continue;
      int matches = 0;
      for (int f = 0; f < points_.frame_count(); ++f) matches += Seen(c, f) && result_.points[f].has_value();
      if (matches > next_matches && matches >= 2 * failed_at[c]) next = c, next_matches = matches;
    }
    if (next < 0) return;
    if (!Resect(next)) {
      failed_at[next] = next_matches;
      continue;
    }
    for (int f = 0; f < points_.frame_count(); ++f) {
      if (Seen(next, f)) TriangulateFrame(f, result_.points[f].has_value());
    }
    Whiten();
  }
}

void Builder::Refine() {
  for (int round = 0; round < options_.refinement_rounds; ++round) {
    for (int f = 0; f < points_.frame_count(); ++f) TriangulateFrame(f, result_.points[f].has_value());
    for (int c = 0; c < points_.camera_count(); ++c) {
      if (!Registered(c)) continue;
      std::vector<Eigen::Vector4d> X;
      Points2 x;
      for (int f = 0; f < points_.frame_count(); ++f) {
        if (result_.inlier(c, f) && result_.points[f]) X.push_back(*result_.points[f]), x.push_back(x_[c][f]);
      }
      if (X.size() >= 6) result_.cameras[c] = ResectLinear(X, x);
    }
    Whiten();
  }
  for (int f = 0; f < points_.frame_count(); ++f) TriangulateFrame(f, result_.points[f].has_value());
}

// A change of projective basis that makes the points' 4xN matrix have orthonormal rows: X' = S^-1 U^T X,
// P' = P U S. It changes nothing observable and keeps the DLT systems well conditioned.
void Builder::Whiten() {
  std::vector<int> frames;
  for (int f = 0; f < points_.frame_count(); ++f) {
    if (result_.points[f]) frames.push_back(f);
  }
  if (frames.size() < 4) return;
  Eigen::Matrix<double, 4, Eigen::Dynamic> X(4, frames.size());
  for (size_t i = 0; i < frames.size(); ++i) X.col(i) = *result_.points[frames[i]];
  const Eigen::JacobiSVD<Eigen::Matrix<double, 4, Eigen::Dynamic>> svd(X, Eigen::ComputeFullU);
  const Eigen::Vector4d s = svd.singularValues() / svd.singularValues()(0);
  if (!(s(3) > 1e-12)) return;
  const Eigen::Matrix4d to_new = s.cwiseInverse().asDiagonal() * svd.matrixU().transpose();
  const Eigen::Matrix4d from_new = svd.matrixU() * s.asDiagonal();
  for (int f : frames) result_.points[f] = (to_new * *result_.points[f]).normalized();
  for (auto& P : result_.cameras) {
    if (P) P = (*P * from_new).normalized();
  }
}

}  // namespace

util::Expected<ProjectiveReconstruction> ReconstructProjective(const LightPoints& points,
                                                               const ProjectiveOptions& options,
                                                               const util::CancelToken* cancel) {
  Builder builder(points, options);
  if (!builder.Seed()) {
    return util::Error{"no pair of cameras shares " + std::to_string(std::max(8, options.min_matches)) +
                       " frames consistent with one epipolar geometry (tolerance " +
                       std::to_string(options.tolerance_px) + " px)"};
  }
  builder.Grow(cancel);
  if (cancel && cancel->cancelled()) return util::Error{"cancelled"};
  builder.Refine();
  return builder.Take();
}

}  // namespace chiro::calib
