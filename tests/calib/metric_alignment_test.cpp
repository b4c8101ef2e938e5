// Scale and axes: each reference recovers a known similarity exactly without noise,
// degrades with noise as its closed form says, and refuses degenerate input.
#include "core/calib/metric_alignment.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "core/calib/camera_centres_file.h"
#include "tests/support/eigen_matchers.h"
#include "tests/support/scene.h"

namespace chiro::calib {
namespace {

// The truth is the test rig in metres, z up, the floor at z = 0; the solver's world is
// the truth moved by this (the similarity that self-calibration cannot see).
camera::Similarity SolverFromTruth() {
  return {0.23, Eigen::AngleAxisd(2.4, Eigen::Vector3d(0.3, -1, 0.7).normalized()).toRotationMatrix(),
          Eigen::Vector3d(-3, 0.5, 7)};
}

struct Scene {
  camera::Calibration truth, solved;
  Eigen::Matrix3Xd truth_points, solved_points;
};

Scene MakeScene(int cameras = 8) {
  Scene scene;
  scene.truth.cameras = test::MakeTestRig(cameras);
  scene.solved = scene.truth;
  scene.solved.TransformWorld(SolverFromTruth());
  const auto points = test::RandomPointsInVolume(20, 5);
  scene.truth_points.resize(3, static_cast<Eigen::Index>(points.size()));
  for (size_t i = 0; i < points.size(); ++i) scene.truth_points.col(static_cast<Eigen::Index>(i)) = points[i];
  scene.solved_points = SolverFromTruth().Apply(scene.truth_points);
  return scene;
}

Eigen::Matrix3Xd Centres(const camera::Calibration& calibration) {
  Eigen::Matrix3Xd centres(3, static_cast<Eigen::Index>(calibration.cameras.size()));
  for (size_t k = 0; k < calibration.cameras.size(); ++k)
    centres.col(static_cast<Eigen::Index>(k)) = calibration.cameras[k].Centre();
  return centres;
}

Eigen::Matrix3Xd Noise(Eigen::Index columns, double sigma, std::mt19937& random) {
  std::normal_distribution<double> normal(0, sigma);
  Eigen::Matrix3Xd noise(3, columns);
  for (Eigen::Index i = 0; i < noise.size(); ++i) noise(i) = normal(random);
  return noise;
}

// n wand positions in the truth's volume, ends `length` apart in random directions.
std::pair<Eigen::Matrix3Xd, Eigen::Matrix3Xd> Wand(int n, double length, std::mt19937& random) {
  Eigen::Matrix3Xd a = Noise(n, 0.3, random).colwise() + Eigen::Vector3d(0, 0, 1.5);
  Eigen::Matrix3Xd direction = Noise(n, 1, random).colwise().normalized();
  return {a, a + length * direction};
}

Eigen::Matrix3Xd FloorPoints(int n, std::mt19937& random) {
  std::uniform_real_distribution<double> uniform(-1, 1);
  Eigen::Matrix3Xd floor = Eigen::Matrix3Xd::Zero(3, n);
  for (int i = 0; i < n; ++i) floor.col(i).head<2>() << uniform(random), uniform(random);
  return floor;
}

TEST(MetricAlignment, CameraCentresRecoverTheTruth) {
  Scene scene = MakeScene();
  MetricReferences references;
  references.camera_centres = Centres(scene.truth);
  auto alignment = AlignMetric(scene.solved, references);
  ASSERT_TRUE(alignment.ok()) << alignment.error().message;
  EXPECT_TRUE(alignment->metric);
  EXPECT_NEAR(alignment->similarity.scale, 1 / SolverFromTruth().scale, 1e-9);
  ASSERT_EQ(alignment->centres->residuals.size(), 8u);
  EXPECT_LT(alignment->centres->rms, 1e-9);
  ApplyAlignment(*alignment, scene.solved, scene.solved_points);
  EXPECT_FALSE(scene.solved.up_to_similarity);
  EXPECT_THAT(scene.solved_points, test::EigenNear(scene.truth_points, 1e-9));
  for (size_t k = 0; k < scene.truth.cameras.size(); ++k) {
    for (Eigen::Index i = 0; i < scene.truth_points.cols(); ++i) {
      const Eigen::Vector3d x = scene.truth_points.col(i);
      EXPECT_LT((scene.solved.cameras[k].Project(x) - scene.truth.cameras[k].Project(x)).norm(), 1e-7);
    }
  }
}

TEST(MetricAlignment, CentreResidualsGrowWithMeasurementNoiseAsTheirClosedFormSays) {
  // Isotropic noise sigma on M measured centres: after fitting the 7 parameters of a similarity
  // the mean squared residual is sigma^2 (3M - 7) / M.
  const Scene scene = MakeScene(21);
  const double sigma = 0.01;
  std::mt19937 random(11);
  double sum_squares = 0, scale_error = 0;
  const int trials = 30;
  for (int t = 0; t < trials; ++t) {
    const Eigen::Matrix3Xd measured = Centres(scene.truth) + Noise(21, sigma, random);
    auto alignment = AlignToCentres(Centres(scene.solved), measured);
    ASSERT_TRUE(alignment.ok()) << alignment.error().message;
    sum_squares += alignment->rms * alignment->rms;
    scale_error = std::max(scale_error, std::abs(alignment->similarity.scale * SolverFromTruth().scale - 1));
  }
  const double expected_ms = sigma * sigma * (3.0 * 21 - 7) / 21;
  EXPECT_NEAR(sum_squares / trials, expected_ms, 0.1 * expected_ms);
  EXPECT_LT(scale_error, 0.02) << "the rig spans about 5 m; 1 cm of noise moves the scale by well under 1%";
}

TEST(MetricAlignment, WandScaleIsExactWithoutNoiseAndItsScoreMeasuresNoise) {
  std::mt19937 random(3);
  auto [a, b] = Wand(50, 0.5, random);
  const camera::Similarity solver = SolverFromTruth();
  auto wand = ScaleFromWand(solver.Apply(a), solver.Apply(b), 0.5);
  ASSERT_TRUE(wand.ok()) << wand.error().message;
  EXPECT_NEAR(wand->scale, 1 / solver.scale, 1e-12);
  EXPECT_NEAR(wand->score_percent, 0, 1e-9);
  EXPECT_EQ(wand->pairs, 50);

  // Noise sigma on each end: a length varies by sigma sqrt(2), the mean of n by sigma sqrt(2 / n).
  const int n = 4000;
  const double sigma = 0.002;
  std::tie(a, b) = Wand(n, 0.5, random);
  wand = ScaleFromWand(a + Noise(n, sigma, random), b + Noise(n, sigma, random), 0.5);
  ASSERT_TRUE(wand.ok());
  EXPECT_NEAR(wand->std_length, sigma * std::sqrt(2.0), 0.05 * sigma * std::sqrt(2.0));
  EXPECT_NEAR(wand->score_percent, 100 * sigma * std::sqrt(2.0) / 0.5, 0.05 * 100 * sigma * std::sqrt(2.0) / 0.5);
  // The noise across the wand lengthens it by 2 sigma^2 / L on average, far below the mean's spread here.
  EXPECT_NEAR(wand->scale, 1, 4 * sigma * std::sqrt(2.0 / n) / 0.5 + 2 * sigma * sigma / (0.5 * 0.5));
}

TEST(MetricAlignment, FloorAndWandGiveMetresWithZUpFromTheFloor) {
  Scene scene = MakeScene();
  std::mt19937 random(4);
  const camera::Similarity solver = SolverFromTruth();
  MetricReferences references;
  auto [a, b] = Wand(10, 0.8, random);
  references.wand_a = solver.Apply(a);
  references.wand_b = solver.Apply(b);
  references.wand_length = 0.8;
  references.floor = solver.Apply(FloorPoints(12, random));
  auto alignment = AlignMetric(scene.solved, references);
  ASSERT_TRUE(alignment.ok()) << alignment.error().message;
  EXPECT_EQ(alignment->axes, "floor");
  EXPECT_TRUE(alignment->metric);
  EXPECT_NEAR(alignment->floor->rms_distance, 0, 1e-9);
  ApplyAlignment(*alignment, scene.solved, scene.solved_points);
  // The floor is z = 0 in both worlds, so heights are the truth's; the rest is a turn about z and a shift.
  EXPECT_THAT(scene.solved_points.row(2), test::EigenNear(scene.truth_points.row(2), 1e-9));
  EXPECT_THAT(Centres(scene.solved).row(2), test::EigenNear(Centres(scene.truth).row(2), 1e-9));
  const Eigen::Matrix3Xd solved = scene.solved_points, truth = scene.truth_points;
  EXPECT_NEAR((solved.col(0) - solved.col(7)).norm(), (truth.col(0) - truth.col(7)).norm(), 1e-9);
}

TEST(MetricAlignment, FloorTiltWithNoiseFollowsItsClosedForm) {
  // n points uniform on a 2 m square, noise sigma: each tilt angle has a standard deviation of
  // sigma / (sqrt(n) * 1 / sqrt(3)), so the tilt's RMS over trials is sqrt(2) of that.
  const Scene scene = MakeScene();
  std::mt19937 random(8);
  const int n = 200, trials = 40;
  const double sigma = 0.005;
  double sum_squares = 0;
  for (int t = 0; t < trials; ++t) {
    auto floor = FitFloor(FloorPoints(n, random) + Noise(n, sigma, random), Centres(scene.truth));
    ASSERT_TRUE(floor.ok()) << floor.error().message;
    ASSERT_GT(floor->up.z(), 0) << "the cameras are above the floor";
    const double tilt = std::acos(std::min(1.0, floor->up.z()));
    sum_squares += tilt * tilt;
  }
  const double expected = std::sqrt(2.0) * sigma * std::sqrt(3.0 / n);
  EXPECT_NEAR(std::sqrt(sum_squares / trials), expected, 0.25 * expected);
}

TEST(MetricAlignment, PlumbLinePointsDown) {
  Scene scene = MakeScene();
  const camera::Similarity solver = SolverFromTruth();
  MetricReferences references;
  references.plumb = {solver.Apply(Eigen::Vector3d(0.3, 0.2, 1.9)), solver.Apply(Eigen::Vector3d(0.3, 0.2, 0.4))};
  auto alignment = AlignMetric(scene.solved, references);
  ASSERT_TRUE(alignment.ok()) << alignment.error().message;
  EXPECT_FALSE(alignment->metric) << "no length: the scale is still the solver's";
  ApplyAlignment(*alignment, scene.solved, scene.solved_points);
  EXPECT_TRUE(scene.solved.up_to_similarity);
  // Heights above the plumb's foot, in the solver's unit.
  const Eigen::RowVectorXd heights = (scene.truth_points.row(2).array() - 0.4).matrix() * solver.scale;
  EXPECT_THAT(scene.solved_points.row(2), test::EigenNear(heights, 1e-9));
}

TEST(MetricAlignment, NothingGivenLeavesTheWorldUpToASimilarity) {
  Scene scene = MakeScene(3);
  auto alignment = AlignMetric(scene.solved, {});
  ASSERT_TRUE(alignment.ok());
  EXPECT_FALSE(alignment->metric);
  EXPECT_EQ(alignment->axes, "as solved");
  const Eigen::Matrix3Xd before = scene.solved_points;
  ApplyAlignment(*alignment, scene.solved, scene.solved_points);
  EXPECT_TRUE(scene.solved.up_to_similarity);
  EXPECT_THAT(scene.solved_points, test::EigenNear(before, 0));
  EXPECT_NE(scene.solved.notes.back().find("up to a similarity"), std::string::npos);
}

void ExpectRefused(const util::Status& status, const std::string& text) {
  ASSERT_FALSE(status.ok()) << "expected a refusal mentioning: " << text;
  EXPECT_NE(status.error().message.find(text), std::string::npos) << status.error().message;
}

template <typename T>
util::Status StatusOf(const util::Expected<T>& e) {
  if (!e) return e.error();
  return util::Ok{};
}

TEST(MetricAlignment, DegenerateInputIsRefusedWithAReason) {
  const Scene scene = MakeScene(4);
  const Eigen::Matrix3Xd centres = Centres(scene.truth);
  ExpectRefused(StatusOf(AlignToCentres(centres.leftCols(2), centres.leftCols(2))), "at least 3");
  ExpectRefused(StatusOf(AlignToCentres(centres, centres.leftCols(3))), "3 measured camera centres for 4 cameras");
  Eigen::Matrix3Xd line(3, 4);
  line << 0, 1, 2, 3, 0, 1, 2, 3, 0, 0, 0, 0;
  ExpectRefused(StatusOf(AlignToCentres(centres, line)), "measured camera centres lie on one line");
  ExpectRefused(StatusOf(FitFloor(line, centres)), "lie on one line");
  ExpectRefused(StatusOf(FitFloor(line.leftCols(2), centres)), "at least 3 points");
  const Eigen::Matrix3Xd ends = centres.leftCols(2);
  ExpectRefused(StatusOf(ScaleFromWand(ends, ends, 0.5)), "at one point");
  ExpectRefused(StatusOf(ScaleFromWand(ends, ends.leftCols(1), 0.5)), "2 first ends and 1 second ends");
  ExpectRefused(StatusOf(ScaleFromWand(ends, -ends, 0)), "must be positive");

  MetricReferences both;
  both.floor = centres;
  both.plumb = {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero()};
  ExpectRefused(StatusOf(AlignMetric(scene.solved, both)), "give one of them");
  MetricReferences over;
  over.camera_centres = centres;
  over.wand_length = 1;
  ExpectRefused(StatusOf(AlignMetric(scene.solved, over)), "give no wand");
  MetricReferences plumb;
  plumb.plumb = {Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones()};
  ExpectRefused(StatusOf(AlignMetric(scene.solved, plumb)), "at one place");
}

TEST(MetricAlignment, PointsOfFramesPicksTheSolvedPointsOrNamesTheMissingFrame) {
  Eigen::Matrix3Xd points(3, 3);
  points << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  const std::vector<int> point_frames = {4, 9, 12};
  auto chosen = PointsOfFrames(points, point_frames, {12, 4}, "--floor-points");
  ASSERT_TRUE(chosen.ok());
  EXPECT_THAT(*chosen, test::EigenNear((Eigen::Matrix<double, 3, 2>() << 3, 1, 6, 4, 9, 7).finished(), 0));
  ExpectRefused(StatusOf(PointsOfFrames(points, point_frames, {5}, "--floor-points")),
                "--floor-points: frame 6 has no solved point");
}

TEST(CameraCentresFile, ReadsOneLinePerCameraAndNamesABadLine) {
  const std::string dir = test::MakeTempDir();
  test::WriteFile(dir + "/centres.dat", "# measured with a tape\n0.25 -0.5 1.75\n\n-1e-1 2 3\n");
  auto centres = ReadCameraCentres(dir + "/centres.dat");
  ASSERT_TRUE(centres.ok()) << centres.error().message;
  EXPECT_THAT(*centres, test::EigenNear((Eigen::Matrix<double, 3, 2>() << 0.25, -0.1, -0.5, 2, 1.75, 3).finished(), 0));
  test::WriteFile(dir + "/bad.dat", "1 2 3\n1 2\n");
  ExpectRefused(StatusOf(ReadCameraCentres(dir + "/bad.dat")), "bad.dat:2: expected a camera centre 'X Y Z', found 2");
  test::WriteFile(dir + "/word.dat", "1 2 x\n");
  ExpectRefused(StatusOf(ReadCameraCentres(dir + "/word.dat")), "word.dat:1: 'x' is not a number");
  test::WriteFile(dir + "/empty.dat", "\n");
  ExpectRefused(StatusOf(ReadCameraCentres(dir + "/empty.dat")), "no camera centres");
}

}  // namespace
}  // namespace chiro::calib
