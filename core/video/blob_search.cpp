#include "core/video/blob_search.h"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/math/confidence_ellipse.h"
#include "core/util/field_check.h"
#include "core/video/grey_level.h"

namespace chiro::video {
namespace {

// The grey levels of the search window, row-major, and where it lies in the image.
struct Window {
  int x0 = 0, y0 = 0, width = 0, height = 0;
  std::vector<float> grey;

  size_t Index(int x, int y) const { return static_cast<size_t>(y) * static_cast<size_t>(width) + size_t(x); }
  float At(int x, int y) const { return grey[Index(x, y)]; }
};

Window ReadWindow(const cv::Mat& bgr, const Eigen::Vector2d& centre, const Eigen::Matrix2d& cov, double chi2,
                  const BlobOptions& options) {
  const double margin = std::ceil(std::sqrt(options.max_area_px / std::numbers::pi)) + 1;
  const double reach_x = std::sqrt(chi2 * cov(0, 0)) + margin, reach_y = std::sqrt(chi2 * cov(1, 1)) + margin;
  // Clamped as doubles first: a gate far off the image must not overflow the int conversion.
  const auto clamp_x = [&](double x) { return static_cast<int>(std::clamp(x, -1.0, double(bgr.cols))); };
  const auto clamp_y = [&](double y) { return static_cast<int>(std::clamp(y, -1.0, double(bgr.rows))); };
  Window w;
  w.x0 = std::max(0, clamp_x(std::floor(centre.x() - reach_x)));
  w.y0 = std::max(0, clamp_y(std::floor(centre.y() - reach_y)));
  const int x1 = std::min(bgr.cols - 1, clamp_x(std::ceil(centre.x() + reach_x)));
  const int y1 = std::min(bgr.rows - 1, clamp_y(std::ceil(centre.y() + reach_y)));
  w.width = std::max(0, x1 - w.x0 + 1);
  w.height = std::max(0, y1 - w.y0 + 1);
  w.grey.resize(w.Index(0, w.height));
  for (int y = 0; y < w.height; ++y) {
    const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(w.y0 + y) + w.x0;
    for (int x = 0; x < w.width; ++x) w.grey[w.Index(x, y)] = static_cast<float>(GreyLevel(row[x]));
  }
  return w;
}

struct Levels {
  double median = 0;   // of the whole window: the background, even where a large blob fills the gate
  double peak = 0;     // inside the gate: a brighter blob outside it does not raise the threshold
  size_t in_gate = 0;  // pixels
};

Levels MeasureLevels(const Window& w, const Eigen::Vector2d& centre, const Eigen::Matrix2d& cov, double chi2) {
  Levels levels;
  // The symmetric part, as MahalanobisSquared takes it; positive definite (checked by the caller).
  const Eigen::Matrix2d information = (0.5 * (cov + cov.transpose())).inverse();
  const double ixx = information(0, 0), ixy = information(0, 1) + information(1, 0), iyy = information(1, 1);
  for (int y = 0; y < w.height; ++y) {
    const double dy = w.y0 + y - centre.y();
    for (int x = 0; x < w.width; ++x) {
      const double dx = w.x0 + x - centre.x();
      if (dx * (ixx * dx + ixy * dy) + iyy * dy * dy > chi2) continue;
      ++levels.in_gate;
      levels.peak = std::max(levels.peak, double(w.At(x, y)));
    }
  }
  if (w.grey.empty()) return levels;
  // The median from a histogram of quarter grey levels: sorting the window took a quarter of the search's time.
  constexpr int kBinsPerGrey = 4;
  std::array<int, 256 * kBinsPerGrey> histogram{};
  for (float g : w.grey) ++histogram[std::min<size_t>(histogram.size() - 1, static_cast<size_t>(g * kBinsPerGrey))];
  const size_t half = w.grey.size() / 2;
  size_t below = 0, bin = 0;
  while (below + static_cast<size_t>(histogram[bin]) <= half) below += static_cast<size_t>(histogram[bin++]);
  levels.median = (static_cast<double>(bin) + 0.5) / kBinsPerGrey;
  return levels;
}

// The running sums of one connected component, in window coordinates.
struct Component {
  std::vector<int> pixels;  // indices into the window
  int area = 0;
  bool touches_edge = false;
  double peak = 0;
  double weight = 0, wx = 0, wy = 0, wxx = 0, wxy = 0, wyy = 0;  // moments weighted by (grey - threshold)^2

  void Add(int x, int y, double grey, double threshold) {
    ++area;
    peak = std::max(peak, grey);
    const double w = (grey - threshold) * (grey - threshold);  // squared: see centroid_px
    weight += w;
    wx += w * x;
    wy += w * y;
    wxx += w * x * x;
    wxy += w * x * y;
    wyy += w * y * y;
  }

  // Ratio of the weighted second-moment eigenvalues, each pixel a unit square (variance 1/12 per axis).
  double Elongation() const {
    const double mx = wx / weight, my = wy / weight;
    const double a = wxx / weight - mx * mx + 1.0 / 12, b = wxy / weight - mx * my;
    const double c = wyy / weight - my * my + 1.0 / 12;
    const double mean = 0.5 * (a + c), spread = std::hypot(0.5 * (a - c), b);
    return (mean + spread) / (mean - spread);
  }
};

// The 8-connected components of the candidate pixels (window indices) above the threshold, in the order of their
// first candidate. Only the candidates are visited: a higher level searches the pixels of the blobs it splits, not
// the window again. mask: the window's size, all zero, and left all zero.
std::vector<Component> LabelComponents(const Window& w, const std::vector<int>& candidates, double threshold,
                                       std::vector<unsigned char>& mask) {
  for (int i : candidates) mask[static_cast<size_t>(i)] = w.grey[static_cast<size_t>(i)] > threshold;
  std::vector<Component> components;
  std::vector<int> stack;
  for (int start : candidates) {
    if (!mask[static_cast<size_t>(start)]) continue;
    Component component;
    mask[static_cast<size_t>(start)] = 0;
    stack.assign(1, start);
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      const int x = i % w.width, y = i / w.width;
      component.pixels.push_back(i);
      component.Add(x, y, w.grey[static_cast<size_t>(i)], threshold);
      if (x == 0 || y == 0 || x == w.width - 1 || y == w.height - 1) component.touches_edge = true;
      for (int ny = std::max(0, y - 1); ny <= std::min(w.height - 1, y + 1); ++ny) {
        for (int nx = std::max(0, x - 1); nx <= std::min(w.width - 1, x + 1); ++nx) {
          const size_t n = w.Index(nx, ny);
          if (!mask[n]) continue;
          mask[n] = 0;
          stack.push_back(static_cast<int>(n));
        }
      }
    }
    components.push_back(std::move(component));
  }
  return components;
}

// The window's pixels above the threshold, ascending.
std::vector<int> PixelsAbove(const Window& w, double threshold) {
  std::vector<int> above;
  for (size_t i = 0; i < w.grey.size(); ++i)
    if (w.grey[i] > threshold) above.push_back(static_cast<int>(i));
  return above;
}

BlobVerdict Judge(const BlobCandidate& blob, bool touches_edge, const BlobOptions& options) {
  if (blob.contrast < options.min_contrast) return BlobVerdict::kLowContrast;
  if (blob.area_px < options.min_area_px) return BlobVerdict::kTooSmall;
  if (blob.area_px > options.max_area_px) return BlobVerdict::kTooLarge;
  if (touches_edge) return BlobVerdict::kCutOff;
  if (blob.elongation > options.max_elongation) return BlobVerdict::kTooElongated;
  return BlobVerdict::kAccepted;
}

// A blob too large, cut off or too elongated may be several things joined (a marker on a bone, two markers
// merged by a bright edge): a higher threshold may separate them. Too faint or too small only get worse.
bool MaySplit(BlobVerdict verdict) {
  return verdict == BlobVerdict::kTooLarge || verdict == BlobVerdict::kCutOff || verdict == BlobVerdict::kTooElongated;
}

BlobCandidate Measure(const Component& component, const Window& window, const Levels& levels,
                      const Eigen::Vector2d& centre, const Eigen::Matrix2d& cov, const BlobOptions& options) {
  BlobCandidate blob;
  blob.centroid_px =
      Eigen::Vector2d(window.x0 + component.wx / component.weight, window.y0 + component.wy / component.weight);
  blob.mahalanobis = std::sqrt(math::MahalanobisSquared(blob.centroid_px - centre, cov));
  blob.area_px = component.area;
  blob.elongation = component.Elongation();
  blob.contrast = component.peak - levels.median;
  blob.peak_grey = component.peak;
  blob.verdict = Judge(blob, component.touches_edge, options);
  return blob;
}

}  // namespace

util::Status BlobOptions::Check() const {
  return util::CheckFields({
      {"fraction", fraction >= 0 && fraction < 1, "must be in [0, 1)", fraction},
      {"min_contrast", min_contrast > 0 && std::isfinite(min_contrast), "must be finite and positive", min_contrast},
      {"min_area_px", min_area_px >= 1, "must be at least 1", min_area_px},
      {"max_area_px", max_area_px >= min_area_px, "must be at least min_area_px", max_area_px},
      {"max_elongation", max_elongation >= 1, "must be at least 1", max_elongation},
      {"threshold_levels", threshold_levels >= 1 && threshold_levels <= 16, "must be in [1, 16]", threshold_levels},
  });
}

const char* BlobVerdictName(BlobVerdict verdict) {
  switch (verdict) {
    case BlobVerdict::kAccepted: return "accepted";
    case BlobVerdict::kLowContrast: return "low contrast";
    case BlobVerdict::kTooSmall: return "too small";
    case BlobVerdict::kTooLarge: return "too large";
    case BlobVerdict::kCutOff: return "cut off by the search window";
    case BlobVerdict::kTooElongated: return "too elongated";
  }
  return "unknown";
}

std::vector<BlobCandidate> FindBlobs(const cv::Mat& bgr, const Eigen::Vector2d& centre_px,
                                     const Eigen::Matrix2d& gate_cov_px2, double chi2, const BlobOptions& options) {
  CHIRO_CHECK_OPTIONS(options);
  if (bgr.empty() || bgr.type() != CV_8UC3 || !centre_px.allFinite() || !(chi2 >= 0)) return {};
  if (std::isinf(math::MahalanobisSquared(Eigen::Vector2d::Zero(), gate_cov_px2))) return {};
  const Window window = ReadWindow(bgr, centre_px, gate_cov_px2, chi2, options);
  const Levels levels = MeasureLevels(window, centre_px, gate_cov_px2, chi2);
  if (levels.in_gate < 3) return {};
  // Level k thresholds at fraction + k (1 - fraction) / threshold_levels of the way from background to peak.
  const auto threshold = [&](int level) {
    const double f = options.fraction + level * (1 - options.fraction) / options.threshold_levels;
    return levels.median + f * std::max(levels.peak - levels.median, options.min_contrast);
  };
  const double gate_radius = std::sqrt(chi2);
  std::vector<BlobCandidate> candidates;
  std::vector<unsigned char> mask(window.grey.size(), 0);
  std::vector<int> pixels = PixelsAbove(window, threshold(0));
  for (int level = 0; !pixels.empty() && level < options.threshold_levels; ++level) {
    const bool last = level + 1 == options.threshold_levels;
    std::vector<int> split;  // the pixels of the blobs searched again, higher
    for (const Component& component : LabelComponents(window, pixels, threshold(level), mask)) {
      const BlobCandidate blob = Measure(component, window, levels, centre_px, gate_cov_px2, options);
      if (!last && MaySplit(blob.verdict) && component.peak > threshold(level + 1)) {
        split.insert(split.end(), component.pixels.begin(), component.pixels.end());
      } else if (blob.mahalanobis <= gate_radius) {
        candidates.push_back(blob);
      }
    }
    pixels.swap(split);
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const BlobCandidate& a, const BlobCandidate& b) { return a.mahalanobis < b.mahalanobis; });
  return candidates;
}

}  // namespace chiro::video
