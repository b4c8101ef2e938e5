#include "widgets/camera_tile.h"

#include <gtest/gtest.h>

#include <cmath>

#include "widgets/image_adjust.h"

namespace chiro::widgets {
namespace {

TEST(ImageAdjust, IdentityLeavesPixelsAndGammaFollowsItsFormula) {
  const cv::Mat identity = AdjustmentLut({});
  for (int i = 0; i < 256; ++i) EXPECT_EQ(identity.at<uchar>(i), i);
  const cv::Mat gamma = AdjustmentLut({0, 1, 2});
  EXPECT_EQ(gamma.at<uchar>(64), std::lround(255 * std::sqrt(64 / 255.0)));
  const cv::Mat bright = AdjustmentLut({0.5, 1, 1});
  EXPECT_EQ(bright.at<uchar>(200), 255) << "clamped";
}

TEST(CameraTile, ImageAndWidgetPixelsMapBothWaysWithPixelCentresAtIntegers) {
  CameraTile tile(0);
  tile.resize(640, 360);
  tile.SetImage(cv::Mat(720, 1280, CV_8UC3, cv::Scalar::all(0)));
  for (const double zoom : {1.0, 3.5}) {
    tile.ZoomAt(zoom, Eigen::Vector2d(400, 300));
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(400, 300), Eigen::Vector2d(410.25, 295.5)})
      EXPECT_LT((tile.ImageFromWidget(tile.WidgetFromImage(p)) - p).norm(), 1e-9);
  }
  tile.ResetView();  // the whole image: 1280 px into 640, so pixel 0's centre is half a tile pixel in
  EXPECT_NEAR(tile.WidgetFromImage(Eigen::Vector2d(0, 0)).x(), 0.25, 1e-9);
  EXPECT_NEAR(tile.WidgetFromImage(Eigen::Vector2d(1279, 719)).x(), 639.75, 1e-9);
}

}  // namespace
}  // namespace chiro::widgets
