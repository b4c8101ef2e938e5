#include "core/calib/projective_ransac.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace chiro::calib {
namespace {

std::vector<int> Sample(int n, int k, std::mt19937& rng) {
  std::vector<int> chosen;
  std::uniform_int_distribution<int> pick(0, n - 1);
  while (static_cast<int>(chosen.size()) < k) {
    const int i = pick(rng);
    if (std::find(chosen.begin(), chosen.end(), i) == chosen.end()) chosen.push_back(i);
  }
  return chosen;
}

template <typename T>
std::vector<T> Pick(const std::vector<T>& all, const std::vector<int>& indices) {
  std::vector<T> picked;
  for (int i : indices) picked.push_back(all[i]);
  return picked;
}

template <typename T>
std::vector<T> Select(const std::vector<T>& all, const std::vector<char>& mask) {
  std::vector<T> picked;
  for (size_t i = 0; i < all.size(); ++i) {
    if (mask[i]) picked.push_back(all[i]);
  }
  return picked;
}

// Iterations for 99.9% confidence of one all-inlier sample of size k at this inlier ratio.
int NeededIterations(double inlier_ratio, int k) {
  const double all_inlier = std::pow(std::clamp(inlier_ratio, 1e-6, 1 - 1e-9), k);
  return static_cast<int>(std::ceil(std::log(1e-3) / std::log(1 - all_inlier)));
}

// The RANSAC loop shared by both fits: Fit(sample indices or mask) -> model, Errors(model) -> per-item error.
template <typename Model, typename FitSample, typename FitMask, typename IsInlier>
std::pair<Model, std::vector<char>> Ransac(int n, int k, const RansacOptions& options, std::mt19937& rng,
                                           FitSample fit_sample, FitMask fit_mask, IsInlier is_inlier) {
  Model best{};
  std::vector<char> best_mask;
  int best_count = -1;
  const auto count_inliers = [&](const Model& model, std::vector<char>& mask) {
    mask.assign(n, 0);
    for (int i = 0; i < n; ++i) mask[i] = is_inlier(model, i);
    return static_cast<int>(std::count(mask.begin(), mask.end(), 1));
  };
  // Local optimisation (Chum et al.'s LO-RANSAC): every new best model is refitted on its inliers while that
  // gains inliers. Minimal samples of points that carry uncorrected distortion extrapolate badly; the refit
  // recovers the consensus they only approximate.
  const auto improve = [&](Model model, std::vector<char> mask, int count) {
    for (int round = 0; round < 4 && count >= k; ++round) {
      std::vector<char> refit_mask;
      const Model refit = fit_mask(mask);
      const int refit_count = count_inliers(refit, refit_mask);
      if (refit_count <= count) break;
      model = refit, mask = std::move(refit_mask), count = refit_count;
    }
    return std::tuple{model, mask, count};
  };
  std::vector<char> mask;
  for (int it = 0, needed = options.iterations; it < std::min(needed, options.iterations); ++it) {
    const Model model = fit_sample(Sample(n, k, rng));
    const int count = count_inliers(model, mask);
    if (count <= best_count) continue;
    std::tie(best, best_mask, best_count) = improve(model, mask, count);
    needed = NeededIterations(static_cast<double>(best_count) / n, k);
  }
  return {best, best_mask};
}

}  // namespace

FundamentalFit RansacFundamental(const Points2& x1, const Points2& x2, const RansacOptions& options,
                                 std::mt19937& rng) {
  FundamentalFit fit;
  const int n = static_cast<int>(x1.size());
  if (n < 8) return fit;
  const double threshold2 = options.threshold * options.threshold;
  auto [F, mask] = Ransac<Eigen::Matrix3d>(
      n, 8, options, rng, [&](const std::vector<int>& s) { return FundamentalEightPoint(Pick(x1, s), Pick(x2, s)); },
      [&](const std::vector<char>& m) { return FundamentalEightPoint(Select(x1, m), Select(x2, m)); },
      [&](const Eigen::Matrix3d& model, int i) { return SampsonDistanceSquared(model, x1[i], x2[i]) < threshold2; });
  fit.F = F;
  fit.inliers = mask;
  fit.inlier_count = static_cast<int>(std::count(mask.begin(), mask.end(), 1));
  return fit;
}

ResectionFit RansacResection(const std::vector<Eigen::Vector4d>& points, const Points2& x, const RansacOptions& options,
                             std::mt19937& rng) {
  ResectionFit fit;
  const int n = static_cast<int>(points.size());
  if (n < 6) return fit;
  auto [P, mask] = Ransac<camera::Matrix34d>(
      n, 6, options, rng, [&](const std::vector<int>& s) { return ResectLinear(Pick(points, s), Pick(x, s)); },
      [&](const std::vector<char>& m) { return ResectLinear(Select(points, m), Select(x, m)); },
      [&](const camera::Matrix34d& model, int i) {
        return (ProjectHomogeneous(model, points[i]) - x[i]).norm() < options.threshold;
      });
  fit.P = P;
  fit.inliers = mask;
  fit.inlier_count = static_cast<int>(std::count(mask.begin(), mask.end(), 1));
  return fit;
}

}  // namespace chiro::calib
