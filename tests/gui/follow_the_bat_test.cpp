// View > Follow the bat (B) in the real window: every tile zoomed onto the bat,
// following it to the next frame, and a tile the person panned left alone.
#include "app/gui/bat_follower.h"

#include <gtest/gtest.h>

#include <QTest>
#include <cstdio>

#include "tests/gui/gui_test_support.h"
#include "tests/support/scene.h"

namespace chiro::gui {
namespace {

using test::WaitUntil;

class FollowTheBat : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::MakeTempDir();
    test::OpenAndShow(window_, test::MakeSmallDemo(dir_ + "/demo"), 2);
  }
  widgets::CameraTile* tile(int k) { return window_.grid()->tile(k); }
  QPoint Middle(int k) { return QPoint(tile(k)->width() / 2, tile(k)->height() / 2); }
  Eigen::Vector2d CentrePx(int k) { return tile(k)->ImageFromWidget(QPointF(Middle(k))); }
  // Every label and prediction the tile's overlay holds is inside the tile.
  void ExpectTheBatInside(int k) {
    const QRectF inside = QRectF(tile(k)->rect());
    int marks = 0;
    std::vector<Eigen::Vector2d> pixels;
    for (const auto& label : tile(k)->overlay().labels)
      if (camera::HasPixel(label.provenance)) pixels.push_back(label.px);
    for (const auto& p : tile(k)->overlay().predictions) pixels.push_back(p.px);
    for (const Eigen::Vector2d& px : pixels) {
      EXPECT_TRUE(inside.contains(tile(k)->WidgetFromImage(px))) << "camera " << k;
      ++marks;
    }
    EXPECT_GT(marks, 0) << "camera " << k;
  }

  std::string dir_;
  MainWindow window_;
};

TEST(BatBox, HoldsTheMarkersWithAMarginAndNothingWithoutMarks) {
  widgets::TileOverlay overlay;
  EXPECT_FALSE(BatBox(overlay));
  overlay.labels.push_back({0, Eigen::Vector2d(100, 200), camera::LabelProvenance::kManual, Qt::red, false});
  overlay.labels.push_back({1, Eigen::Vector2d(0, 0), camera::LabelProvenance::kUntrackable, Qt::red, false});
  overlay.predictions.push_back({2, Eigen::Vector2d(300, 240), Eigen::Matrix2d::Identity(), Qt::red});
  const auto box = BatBox(overlay);
  ASSERT_TRUE(box);
  EXPECT_TRUE(box->contains(Eigen::Vector2d(100, 200)) && box->contains(Eigen::Vector2d(300, 240)));
  EXPECT_FALSE(box->contains(Eigen::Vector2d(5, 5))) << "an untrackable mark has no pixel";
  EXPECT_NEAR(box->center().x(), 200, 1e-9);
  EXPECT_GT(box->sizes().x(), 200 + 2 * 24 - 1e-9);
}

TEST(FollowZoom, ZoomsOutAtOnceButInOnlyWhenTheBatFitsMuchTighter) {
  EXPECT_EQ(FollowZoom(4, 3), 3) << "the bat outgrew the view";
  EXPECT_EQ(FollowZoom(4, 5), 4) << "a wing beat: no rezoom";
  EXPECT_EQ(FollowZoom(4, 8), 8);
}

TEST_F(FollowTheBat, ZoomsEveryTileOntoTheBatFollowsItAndLeavesAPannedTileAlone) {
  QTest::keyClick(&window_, Qt::Key_B);
  ASSERT_TRUE(window_.follower().on());
  for (int k = 0; k < window_.grid()->count(); ++k) {
    EXPECT_GT(tile(k)->zoom(), 1.5) << "the bat fills a few percent of a tile; camera " << k;
    ExpectTheBatInside(k);
  }
  const QString shot = QString::fromStdString(dir_ + "/follow.png");
  ASSERT_TRUE(window_.grid()->grab().save(shot));
  std::printf("follow the bat: %s\n", qPrintable(shot));

  // The person pans camera 1 with a right drag.
  QTest::mousePress(tile(1), Qt::RightButton, Qt::NoModifier, Middle(1));
  test::MoveMouse(tile(1), Middle(1) + QPoint(40, 25), Qt::RightButton);
  QTest::mouseRelease(tile(1), Qt::RightButton, Qt::NoModifier, Middle(1) + QPoint(40, 25));
  EXPECT_TRUE(window_.follower().left_alone(1));
  const Eigen::Vector2d panned = CentrePx(1);
  const double panned_zoom = tile(1)->zoom();

  const Eigen::Vector2d before = CentrePx(0);
  QTest::keyClick(&window_, Qt::Key_Right);
  ASSERT_TRUE(WaitUntil([&] { return window_.VisibleFramesShown(); }));
  ASSERT_EQ(window_.document()->frame(), 3);
  const auto box = BatBox(tile(0)->overlay());
  ASSERT_TRUE(box);
  EXPECT_LT((CentrePx(0) - box->center()).norm(), 0.5) << "camera 0 is centred on the bat of frame 3";
  EXPECT_GT((CentrePx(0) - before).norm(), 0.1) << "and the bat moved";
  ExpectTheBatInside(0);
  EXPECT_LT((CentrePx(1) - panned).norm(), 1e-9) << "the panned tile stays where the person put it";
  EXPECT_EQ(tile(1)->zoom(), panned_zoom);

  // Off and on again: camera 1 follows again.
  QTest::keyClick(&window_, Qt::Key_B);
  QTest::keyClick(&window_, Qt::Key_B);
  const auto box1 = BatBox(tile(1)->overlay());
  ASSERT_TRUE(box1);
  EXPECT_LT((CentrePx(1) - box1->center()).norm(), 0.5);
}

}  // namespace
}  // namespace chiro::gui
