#include "core/video/blob_search.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "core/math/assignment.h"
#include "core/math/confidence_ellipse.h"
#include "core/video/blob_centroid.h"

namespace chiro::video {
namespace {

const double kChi2 = math::ChiSquareTwoDof(0.99);
const Eigen::Matrix2d kGate = 9 * Eigen::Matrix2d::Identity();  // 3 px standard deviation: a 8.8 px radius

// A grey canvas (background 22, Gaussian noise of `noise` grey levels) to draw on, then turned into BGR.
class Canvas {
 public:
  explicit Canvas(double noise, int width = 120, int height = 90) : grey_(height, width, 22.0) {
    std::mt19937 rng(7);
    std::normal_distribution<double> n(0, noise > 0 ? noise : 1);
    if (noise > 0) ForEachPixel([&](double& g, int, int) { g += n(rng); });
  }
  Canvas& Dot(const Eigen::Vector2d& centre, double sigma_px, double amplitude = 200) {
    ForEachPixel([&](double& g, int x, int y) {
      const double r2 = (Eigen::Vector2d(x, y) - centre).squaredNorm();
      g += amplitude * std::exp(-r2 / (2 * sigma_px * sigma_px));
    });
    return *this;
  }
  // A bright bone under the markers, as the renderer draws it (grey 160, 2 px thick).
  Canvas& Line(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    cv::line(grey_, cv::Point2d(a.x(), a.y()), cv::Point2d(b.x(), b.y()), cv::Scalar(160), 2);
    return *this;
  }
  // A dot painted over what is there (a marker hides the bone under it), brightest 22 + amplitude.
  Canvas& PaintDot(const Eigen::Vector2d& centre, double sigma_px, double amplitude = 200) {
    ForEachPixel([&](double& g, int x, int y) {
      const double r2 = (Eigen::Vector2d(x, y) - centre).squaredNorm();
      g = std::max(g, 22 + amplitude * std::exp(-r2 / (2 * sigma_px * sigma_px)));
    });
    return *this;
  }
  cv::Mat Bgr() const {
    cv::Mat grey8, bgr;
    grey_.convertTo(grey8, CV_8U);
    cv::cvtColor(grey8, bgr, cv::COLOR_GRAY2BGR);
    return bgr;
  }

 private:
  // In order, on this thread (cv::Mat::forEach runs in parallel, which would scramble the noise's sequence).
  template <typename F>
  void ForEachPixel(F f) {
    for (int y = 0; y < grey_.rows; ++y) {
      for (int x = 0; x < grey_.cols; ++x) f(grey_(y, x), x, y);
    }
  }

  cv::Mat_<double> grey_;
};

int CountAccepted(const std::vector<BlobCandidate>& blobs) {
  return static_cast<int>(std::count_if(blobs.begin(), blobs.end(),
                                        [](const BlobCandidate& b) { return b.verdict == BlobVerdict::kAccepted; }));
}

// The worst centroid error of a Gaussian dot over a 5 x 5 grid of sub-pixel positions, away from the guess.
double WorstCentroidError(double noise, double sigma_px) {
  const Eigen::Vector2d guess(60, 45);
  double worst = 0;
  for (int i = 0; i < 25; ++i) {
    const int column = i % 5, row = i / 5;  // of the grid of offsets
    const Eigen::Vector2d centre = guess + Eigen::Vector2d(0.2 * column + 0.1 - 1.5, 0.2 * row + 0.05 + 1.0);
    const cv::Mat image = Canvas(noise).Dot(centre, sigma_px).Bgr();
    const std::vector<BlobCandidate> blobs = FindBlobs(image, guess, kGate, kChi2);
    EXPECT_EQ(blobs.size(), 1u) << "dot at " << centre.transpose();
    if (blobs.size() != 1) return INFINITY;
    const BlobCandidate& blob = blobs[0];
    EXPECT_EQ(blob.verdict, BlobVerdict::kAccepted) << BlobVerdictName(blob.verdict);
    EXPECT_NEAR(blob.mahalanobis, std::sqrt(math::MahalanobisSquared(blob.centroid_px - guess, kGate)), 1e-12);
    // The drawn amplitude at the brightest pixel, up to 0.7 px from the centre (200 exp(-0.5 / 4.5) = 179).
    EXPECT_GT(blob.contrast, 170);
    EXPECT_LT(blob.contrast, 212);
    EXPECT_NEAR(blob.peak_grey, 22 + blob.contrast, 1.5);  // on the background of 22 grey levels
    EXPECT_LT(blob.elongation, 1.5);  // round
    // Above half the peak, a Gaussian covers pi * 2 ln 2 * sigma^2 pixels (9.8 for sigma 1.5).
    EXPECT_NEAR(blob.area_px, M_PI * 2 * std::log(2.0) * sigma_px * sigma_px, 0.4 * sigma_px * sigma_px + 2);
    worst = std::max(worst, (blob.centroid_px - centre).norm());
  }
  return worst;
}

TEST(FindBlobs, SubPixelCentroidOfAGaussianDotWithin0_05Px) {
  EXPECT_LE(WorstCentroidError(3, 1.5), 0.05);  // 3 grey levels of noise on a dot of 200
  // Without noise, what is left is the bias of sampling the dot on pixels.
  EXPECT_LE(WorstCentroidError(0, 1.5), 0.02);
  EXPECT_LE(WorstCentroidError(0, 2.5), 0.02);
}

TEST(FindBlobs, FindsTheDotSnappingFinds) {
  const Eigen::Vector2d centre(61.3, 44.6), guess(60, 45);
  const cv::Mat image = Canvas(0).Dot(centre, 1.5).Bgr();
  const std::vector<BlobCandidate> blobs = FindBlobs(image, guess, kGate, kChi2);
  const std::optional<Eigen::Vector2d> snapped = BlobCentroid(image, guess, kGate, kChi2);
  ASSERT_EQ(blobs.size(), 1u);
  ASSERT_TRUE(snapped);
  EXPECT_LT((blobs[0].centroid_px - *snapped).norm(), 0.1);
}

TEST(FindBlobs, TwoDotsInOneGateGiveTwoCandidatesNearestFirst) {
  const Eigen::Vector2d guess(60, 45), near(62.2, 44.1), far(55.4, 49.3);
  const cv::Mat image = Canvas(3).Dot(near, 1.5).Dot(far, 1.5, 180).Bgr();
  const std::vector<BlobCandidate> blobs = FindBlobs(image, guess, kGate, kChi2);
  ASSERT_EQ(blobs.size(), 2u);
  EXPECT_EQ(CountAccepted(blobs), 2);
  EXPECT_LT((blobs[0].centroid_px - near).norm(), 0.1);
  EXPECT_LT((blobs[1].centroid_px - far).norm(), 0.1);
  EXPECT_LT(blobs[0].mahalanobis, blobs[1].mahalanobis);
}

TEST(FindBlobs, ADotOutsideTheGateIsNotReturnedThoughItIsInTheWindow) {
  // A gate 4 px wide in x and 1.5 px tall in y (99%: 12 px and 4.6 px): a dot 9 px to the side is in, 9 px
  // below is out, though both lie in the search window.
  const Eigen::Matrix2d gate = Eigen::Vector2d(16, 2.25).asDiagonal();
  const Eigen::Vector2d guess(60, 45), side(69, 45.3), below(60.4, 54);
  const cv::Mat image = Canvas(3).Dot(side, 1.5).Dot(below, 1.5).Bgr();
  const std::vector<BlobCandidate> blobs = FindBlobs(image, guess, gate, kChi2);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_LT((blobs[0].centroid_px - side).norm(), 0.1);
  EXPECT_TRUE(FindBlobs(Canvas(3).Dot(below, 1.5).Bgr(), guess, gate, kChi2).empty());
}

TEST(FindBlobs, AMarkerOnABrightBoneComesApartAtAHigherThreshold) {
  const Eigen::Vector2d centre(61.3, 44.6), guess(60, 45);
  const cv::Mat image = Canvas(3).Line({30, 46}, {95, 43}).PaintDot(centre, 1.5, 228).Bgr();
  const std::vector<BlobCandidate> blobs = FindBlobs(image, guess, kGate, kChi2);
  ASSERT_EQ(CountAccepted(blobs), 1);
  EXPECT_EQ(blobs[0].verdict, BlobVerdict::kAccepted);
  EXPECT_LT((blobs[0].centroid_px - centre).norm(), 0.1);
  // At the first threshold alone the bone and the marker are one line, cut off by the window.
  BlobOptions one_level;
  one_level.threshold_levels = 1;
  const std::vector<BlobCandidate> joined = FindBlobs(image, guess, kGate, kChi2, one_level);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_EQ(joined[0].verdict, BlobVerdict::kCutOff) << BlobVerdictName(joined[0].verdict);
}

TEST(FindBlobs, TwoMarkersJoinedByABoneGiveTwoCandidates) {
  const Eigen::Vector2d guess(60, 45), left(57.2, 45.3), right(63.6, 44.4);
  const cv::Mat image = Canvas(3).Line(left, right).PaintDot(left, 1.5, 228).PaintDot(right, 1.5, 228).Bgr();
  const std::vector<BlobCandidate> blobs = FindBlobs(image, guess, kGate, kChi2);
  ASSERT_EQ(blobs.size(), 2u);
  EXPECT_EQ(CountAccepted(blobs), 2);
  EXPECT_LT((blobs[0].centroid_px - left).norm(), 0.1);  // 2.8 px from the guess, the other 3.6
  EXPECT_LT((blobs[1].centroid_px - right).norm(), 0.1);
}

// Contention inside one camera, as auto-labelling settles it: every prediction's accepted blobs pooled (one
// column per blob, however many gates found it), squared Mahalanobis cost, pairs outside a gate forbidden, and
// no blob at the gate's own cost. Returns each prediction's blob, or none.
std::vector<std::optional<Eigen::Vector2d>> Settle(const cv::Mat& image,
                                                   const std::vector<Eigen::Vector2d>& predictions) {
  std::vector<Eigen::Vector2d> blobs;
  for (const Eigen::Vector2d& p : predictions) {
    for (const BlobCandidate& b : FindBlobs(image, p, kGate, kChi2)) {
      const auto same = [&](const Eigen::Vector2d& x) { return (x - b.centroid_px).norm() < 1; };
      if (b.verdict == BlobVerdict::kAccepted && std::none_of(blobs.begin(), blobs.end(), same))
        blobs.push_back(b.centroid_px);
    }
  }
  Eigen::MatrixXd cost(static_cast<Eigen::Index>(predictions.size()), static_cast<Eigen::Index>(blobs.size()));
  for (Eigen::Index r = 0; r < cost.rows(); ++r) {
    for (Eigen::Index c = 0; c < cost.cols(); ++c) {
      const double d2 = math::MahalanobisSquared(blobs[size_t(c)] - predictions[size_t(r)], kGate);
      cost(r, c) = d2 <= kChi2 ? d2 : math::kForbidden;
    }
  }
  std::vector<std::optional<Eigen::Vector2d>> settled;
  for (int c : math::SolveAssignment(cost, kChi2).column_of_row) {
    settled.push_back(c < 0 ? std::nullopt : std::optional(blobs[size_t(c)]));
  }
  return settled;
}

TEST(FindBlobs, OneAssignmentSettlesTwoPredictionsSharingABlobAndAGateHoldingTwo) {
  const Eigen::Vector2d shared(40.3, 45.2), near(80.4, 44.7), far(85.1, 48.6);
  const cv::Mat image = Canvas(3).Dot(shared, 1.5).Dot(near, 1.5).Dot(far, 1.5).Bgr();
  // Predictions 0 and 1 both hold only `shared` (0 nearer); prediction 2 holds `near` and `far`.
  const std::vector<Eigen::Vector2d> predictions = {{39.5, 45.8}, {43.6, 47.1}, {79.8, 45.5}};
  const std::vector<std::optional<Eigen::Vector2d>> settled = Settle(image, predictions);
  ASSERT_EQ(settled.size(), 3u);
  ASSERT_TRUE(settled[0]);
  EXPECT_LT((*settled[0] - shared).norm(), 0.1);
  EXPECT_FALSE(settled[1]);
  ASSERT_TRUE(settled[2]);
  EXPECT_LT((*settled[2] - near).norm(), 0.1);
  // Prediction 1 alone takes the blob it shared.
  const std::vector<std::optional<Eigen::Vector2d>> alone = Settle(image, {predictions[1]});
  ASSERT_TRUE(alone[0]);
  EXPECT_LT((*alone[0] - shared).norm(), 0.1);
}

TEST(FindBlobs, ALineIsTooElongated) {
  cv::Mat image = Canvas(3).Bgr();
  cv::line(image, cv::Point(52, 43), cv::Point(68, 47), cv::Scalar::all(230), 2);
  const std::vector<BlobCandidate> blobs = FindBlobs(image, Eigen::Vector2d(60, 45), kGate, kChi2);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_EQ(blobs[0].verdict, BlobVerdict::kTooElongated) << BlobVerdictName(blobs[0].verdict);
  EXPECT_GT(blobs[0].elongation, 20);  // (17^2 / 12) / (2^2 / 12) for a 17 x 2 bar, about 70
  BlobOptions lenient;
  lenient.max_elongation = 1000;
  EXPECT_EQ(FindBlobs(image, Eigen::Vector2d(60, 45), kGate, kChi2, lenient)[0].verdict, BlobVerdict::kAccepted);
}

TEST(FindBlobs, ADiscLargerThanMaxAreaIsTooLarge) {
  cv::Mat image = Canvas(3).Bgr();
  cv::circle(image, cv::Point(61, 44), 10, cv::Scalar::all(230), cv::FILLED);  // about 317 pixels
  const std::vector<BlobCandidate> blobs = FindBlobs(image, Eigen::Vector2d(60, 45), kGate, kChi2);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_EQ(blobs[0].verdict, BlobVerdict::kTooLarge) << BlobVerdictName(blobs[0].verdict);
  EXPECT_NEAR(blobs[0].area_px, M_PI * 10 * 10, 25);
  EXPECT_LT((blobs[0].centroid_px - Eigen::Vector2d(61, 44)).norm(), 0.05);  // uniform and symmetric
  BlobOptions lenient;
  lenient.max_area_px = 400;
  EXPECT_EQ(FindBlobs(image, Eigen::Vector2d(60, 45), kGate, kChi2, lenient)[0].verdict, BlobVerdict::kAccepted);
}

TEST(FindBlobs, AFaintDotHasTooLittleContrast) {
  const cv::Mat image = Canvas(1).Dot(Eigen::Vector2d(61.4, 44.2), 2.5, 15).Bgr();
  const std::vector<BlobCandidate> blobs = FindBlobs(image, Eigen::Vector2d(60, 45), kGate, kChi2);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_EQ(blobs[0].verdict, BlobVerdict::kLowContrast) << BlobVerdictName(blobs[0].verdict);
  EXPECT_NEAR(blobs[0].contrast, 15, 3);
  BlobOptions lenient;
  lenient.min_contrast = 10;
  EXPECT_EQ(CountAccepted(FindBlobs(image, Eigen::Vector2d(60, 45), kGate, kChi2, lenient)), 1);
}

// In a gate only a pixel or so wide the threshold follows the gate's own peak, so two noisy pixels on a membrane
// pass the contrast check: too small to be a dot (docs/video.md, min_area_px).
TEST(FindBlobs, TwoBrightPixelsInANarrowGateAreTooSmall) {
  const cv::Mat image =
      Canvas(0).Dot(Eigen::Vector2d(60, 45), 0.25, 30).Dot(Eigen::Vector2d(61, 45), 0.25, 30).Bgr();
  const Eigen::Matrix2d narrow = 0.36 * Eigen::Matrix2d::Identity();
  const std::vector<BlobCandidate> blobs = FindBlobs(image, Eigen::Vector2d(60.5, 45), narrow, kChi2);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_EQ(blobs[0].area_px, 2);
  EXPECT_GE(blobs[0].contrast, BlobOptions{}.min_contrast);
  EXPECT_EQ(blobs[0].verdict, BlobVerdict::kTooSmall) << BlobVerdictName(blobs[0].verdict);
  BlobOptions two_pixels;
  two_pixels.min_area_px = 2;
  EXPECT_EQ(CountAccepted(FindBlobs(image, Eigen::Vector2d(60.5, 45), narrow, kChi2, two_pixels)), 1);
}

TEST(FindBlobs, ADotCutByTheImageEdgeIsCutOff) {
  // Sigma 2.5: searched up to the highest threshold (a cut-off blob may split), half a dot of 1.5 px is smaller
  // than min_area_px there, and too small is judged first.
  const cv::Mat image = Canvas(3).Dot(Eigen::Vector2d(0.5, 30), 2.5).Bgr();
  const std::vector<BlobCandidate> blobs = FindBlobs(image, Eigen::Vector2d(2, 30), kGate, kChi2);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_EQ(blobs[0].verdict, BlobVerdict::kCutOff) << BlobVerdictName(blobs[0].verdict);
}

TEST(FindBlobs, AnEmptyGateGivesNone) {
  EXPECT_TRUE(FindBlobs(Canvas(0).Bgr(), Eigen::Vector2d(60, 45), kGate, kChi2).empty());
  // Noise alone (up to 4 grey levels, the rendered videos' and a quarter of min_contrast) may leave a speck
  // above the threshold, never an accepted blob.
  for (double noise : {2.0, 3.0, 4.0}) {
    EXPECT_EQ(CountAccepted(FindBlobs(Canvas(noise).Bgr(), Eigen::Vector2d(60, 45), kGate, kChi2)), 0) << noise;
  }
  // A dot elsewhere in the image is not in this gate.
  EXPECT_TRUE(
      FindBlobs(Canvas(3).Dot(Eigen::Vector2d(20, 20), 1.5).Bgr(), Eigen::Vector2d(90, 60), kGate, kChi2).empty());
}

TEST(FindBlobs, BadInputGivesNone) {
  const cv::Mat image = Canvas(3).Dot(Eigen::Vector2d(60, 45), 1.5).Bgr();
  const Eigen::Vector2d centre(60, 45);
  EXPECT_TRUE(FindBlobs(cv::Mat(), centre, kGate, kChi2).empty());
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  EXPECT_TRUE(FindBlobs(grey, centre, kGate, kChi2).empty());
  EXPECT_TRUE(FindBlobs(image, Eigen::Vector2d(NAN, 45), kGate, kChi2).empty());
  EXPECT_TRUE(FindBlobs(image, centre, Eigen::Matrix2d::Zero(), kChi2).empty());
  EXPECT_TRUE(FindBlobs(image, Eigen::Vector2d(1e12, -1e12), kGate, kChi2).empty());
  EXPECT_TRUE(FindBlobs(image, centre, kGate, NAN).empty());
}

TEST(BlobOptions, CheckSaysWhatWasExpected) {  // each field's refusal: tests/options/options_check_test.cpp
  BlobOptions options;
  options.max_area_px = 1;
  EXPECT_EQ(options.Check().error().message, "max_area_px must be at least min_area_px (is 1)");
}

}  // namespace
}  // namespace chiro::video
