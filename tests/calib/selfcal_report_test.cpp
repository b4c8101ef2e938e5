#include "core/calib/selfcal_report.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace chiro::calib {
namespace {

SelfCalReport TwoCameras() {
  SelfCalReport report;
  report.mean_px = 0.41;
  report.points = 812;
  report.observations = 2950;
  report.cameras = {{"cam1", 800, 0.38, 0.9, false}, {"cam2", 640, 2.7, 6.1, true}};
  return report;
}

TEST(SelfCalReport, HoldsTheResidualsPerCameraAndOverall) {
  const nlohmann::json json = nlohmann::json::parse(FormatSelfCalReport(TwoCameras()));
  EXPECT_DOUBLE_EQ(json["mean_px"].get<double>(), 0.41);
  EXPECT_EQ(json["points"].get<int>(), 812);
  EXPECT_EQ(json["observations"].get<int>(), 2950);
  ASSERT_EQ(json["cameras"].size(), 2u);
  const nlohmann::json& cam2 = json["cameras"][1];
  EXPECT_EQ(cam2["name"], "cam2");
  EXPECT_EQ(cam2["points"].get<int>(), 640);
  EXPECT_DOUBLE_EQ(cam2["mean_px"].get<double>(), 2.7);
  EXPECT_DOUBLE_EQ(cam2["p95_px"].get<double>(), 6.1);
  EXPECT_TRUE(cam2["dropped"].get<bool>());
  EXPECT_FALSE(json["cameras"][0]["dropped"].get<bool>());
  // No reference given: the world is the solver's.
  EXPECT_FALSE(json["metric"].get<bool>());
  EXPECT_EQ(json["world"], "up to a similarity");
  EXPECT_EQ(json["alignment"]["axes"], "");
  EXPECT_FALSE(json["alignment"].contains("wand"));
}

TEST(SelfCalReport, SaysWhichScaleAndAxesWereApplied) {
  SelfCalReport report = TwoCameras();
  MetricAlignment& alignment = report.alignment;
  alignment.metric = true;
  alignment.axes = "camera centres";
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  alignment.similarity = {4.5, R, Eigen::Vector3d(1, 2, 3)};
  alignment.wand = WandScale{4.5, 0.2, 0.001, 0.5, 30};
  alignment.centres = CentreAlignment{alignment.similarity, {0.004, 0.002}, 0.0032};
  const nlohmann::json json = nlohmann::json::parse(FormatSelfCalReport(report));
  EXPECT_TRUE(json["metric"].get<bool>());
  EXPECT_EQ(json["world"], "metres");
  const nlohmann::json& a = json["alignment"];
  EXPECT_EQ(a["axes"], "camera centres");
  EXPECT_DOUBLE_EQ(a["scale"].get<double>(), 4.5);
  EXPECT_DOUBLE_EQ(a["rotation"][0][1].get<double>(), R(0, 1));
  EXPECT_DOUBLE_EQ(a["rotation"][1][0].get<double>(), R(1, 0));
  EXPECT_DOUBLE_EQ(a["translation"][2].get<double>(), 3);
  EXPECT_EQ(a["wand"]["pairs"].get<int>(), 30);
  EXPECT_DOUBLE_EQ(a["wand"]["score_percent"].get<double>(), 0.5);
  EXPECT_EQ(a["camera_centres"]["residuals"][1]["name"], "cam2");
  EXPECT_DOUBLE_EQ(a["camera_centres"]["residuals"][1]["residual_m"].get<double>(), 0.002);
  EXPECT_FALSE(a.contains("floor"));
}

}  // namespace
}  // namespace chiro::calib
