#include "core/video/blob_centroid.h"

#include <gtest/gtest.h>

#include <random>

namespace chiro::video {
namespace {

cv::Mat DotImage(const Eigen::Vector2d& centre, double sigma_px) {
  cv::Mat image(60, 80, CV_8UC3);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 3);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const double r2 = (Eigen::Vector2d(x, y) - centre).squaredNorm();
      const double grey = 22 + noise(rng) + 220 * std::exp(-r2 / (2 * sigma_px * sigma_px));
      image.at<cv::Vec3b>(y, x) = cv::Vec3b::all(cv::saturate_cast<uchar>(grey));
    }
  }
  return image;
}

TEST(BlobCentroid, FindsASubPixelDotCentreFromAnOffGuess) {
  const Eigen::Vector2d centre(40.3, 25.7);
  const cv::Mat image = DotImage(centre, 1.5);
  const auto snapped = BlobCentroid(image, Eigen::Vector2d(42, 24), 9 * Eigen::Matrix2d::Identity(), 5.991);
  ASSERT_TRUE(snapped);
  EXPECT_LT((*snapped - centre).norm(), 0.1);
}

TEST(BlobCentroid, AFlatRegionOrADotOutsideTheEllipseGivesNothing) {
  const cv::Mat image = DotImage(Eigen::Vector2d(10, 10), 1.5);
  EXPECT_FALSE(BlobCentroid(image, Eigen::Vector2d(60, 40), 4 * Eigen::Matrix2d::Identity(), 5.991));
  EXPECT_FALSE(BlobCentroid(cv::Mat(), Eigen::Vector2d(1, 1), Eigen::Matrix2d::Identity(), 5.991));
}

}  // namespace
}  // namespace chiro::video
