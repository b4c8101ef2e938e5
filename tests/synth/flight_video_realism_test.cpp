// The realism of the rendered flight videos (core/synth/render_realism.h), each effect on a constructed scene:
// dots on a skeleton of free points, seen by one camera of the synthetic rig, noise-free unless noise is tested.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/math/confidence_ellipse.h"
#include "core/synth/camera_rig.h"
#include "core/synth/distractors.h"
#include "core/synth/flight_video.h"
#include "core/video/blob_search.h"

namespace chiro::synth {
namespace {

constexpr double kFps = 120;
const Eigen::Vector3d kTarget(0, 0, 1.5);  // the rig's target

struct Point {
  std::string name;
  Eigen::Vector3d x;
  bool lifted = false;  // moves with the one DOF, "lift", along the world's z
};

// A root link holding the still points and a child sliding along z (one prismatic DOF) holding the lifted ones.
kinematics::Skeleton PointSkeleton(const std::vector<Point>& points) {
  kinematics::DhRow fixed, lift;
  fixed.type = kinematics::JointType::kFixed;
  lift.type = kinematics::JointType::kPrismatic;
  lift.dof_name = "lift";
  lift.lower = -10;
  lift.upper = 10;
  const std::vector<kinematics::Link> links = {{.name = "root", .parent = -1, .group = 1, .rows = {fixed}},
                                               {.name = "slider", .parent = 0, .group = 1, .rows = {lift}}};
  std::vector<kinematics::Marker> markers;
  for (const Point& p : points) markers.push_back({.name = p.name, .link = p.lifted ? 1 : 0, .x_in_link = p.x});
  return kinematics::Skeleton("points", {"all"}, links, markers);
}

// Frames of the lift rising at speed_m_per_s.
Flight LiftFlight(int frames, double speed_m_per_s) {
  Flight flight;
  flight.q.resize(frames, 1);
  for (int f = 0; f < frames; ++f) {
    flight.times_s.push_back(f / kFps);
    flight.q(f, 0) = speed_m_per_s * f / kFps;
  }
  return flight;
}

camera::Camera OneCamera(double elevation_deg) {
  return MakeCameraRig({.num_cameras = 1, .min_elevation_deg = elevation_deg, .max_elevation_deg = elevation_deg})[0];
}

// Realism on, without noise or distractors, so a dot's pixels are its light alone.
VideoRenderOptions Clean() {
  VideoRenderOptions options;
  options.noise_grey = 0;
  options.realism.shot_noise_gain = 0;
  options.realism.static_distractors = options.realism.moving_distractors = 0;
  return options;
}

double Grey(const cv::Mat& image, const Eigen::Vector2d& px) {
  const int x = std::clamp(static_cast<int>(std::lround(px.x())), 0, image.cols - 1);
  const int y = std::clamp(static_cast<int>(std::lround(px.y())), 0, image.rows - 1);
  const cv::Vec3b v = image.at<cv::Vec3b>(y, x);
  return (v[0] + v[1] + v[2]) / 3.0;
}

// The light's (grey - background) total and second moments in a window around px.
struct Light {
  double total = 0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
};
Light MeasureLight(const cv::Mat& image, const Eigen::Vector2d& px, int half_width, double background) {
  Light light;
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (int y = static_cast<int>(px.y()) - half_width; y <= static_cast<int>(px.y()) + half_width; ++y) {
    for (int x = static_cast<int>(px.x()) - half_width; x <= static_cast<int>(px.x()) + half_width; ++x) {
      const double w = Grey(image, Eigen::Vector2d(x, y)) - background;
      const Eigen::Vector2d at(x, y);
      light.total += w;
      light.mean += w * at;
      second += w * at * at.transpose();
    }
  }
  light.mean /= light.total;
  light.covariance = second / light.total - light.mean * light.mean.transpose();
  return light;
}

TEST(FlightVideoRealism, AFastDotIsSmearedAlongItsImageVelocityAndAStillOneIsRound) {
  const kinematics::Skeleton points = PointSkeleton(
      {{"still", kTarget + Eigen::Vector3d(0, 0, 0)}, {"fast", kTarget + Eigen::Vector3d(0, 0.3, 0), true}});
  const double speed = 5;  // m/s
  const Flight flight = LiftFlight(3, speed);
  const camera::Camera camera = OneCamera(10);
  VideoRenderOptions options = Clean();
  options.realism.exposure_s = 1 / kFps;
  options.realism.dot_light_grey = 150;  // below saturation, so the light's moments are the dot's
  const cv::Mat image = RenderFlightFrame(points, flight, 1, kFps, camera, options, 1);

  const Eigen::Vector2d still_px = camera.Project(kTarget);
  const Light still = MeasureLight(image, still_px, 8, options.background_grey);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> round(still.covariance);
  EXPECT_LT(round.eigenvalues()(1) / round.eigenvalues()(0), 1.05) << "a still dot is round";

  const auto fast_at = [&](int f) { return camera.Project(kTarget + Eigen::Vector3d(0, 0.3, flight.q(f, 0))); };
  const Eigen::Vector2d velocity = (fast_at(2) - fast_at(0)) * kFps / 2;  // px/s
  const Light fast = MeasureLight(image, fast_at(1), 16, options.background_grey);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> smear(fast.covariance);
  EXPECT_GT(smear.eigenvalues()(1) / smear.eigenvalues()(0), 4) << "elongated";
  EXPECT_GT(std::abs(smear.eigenvectors().col(1).dot(velocity.normalized())), 0.995) << "along the image velocity";
  // A dot swept uniformly over a length L adds L^2 / 12 to its variance along the sweep.
  const double length = velocity.norm() * options.realism.exposure_s;
  EXPECT_NEAR(smear.eigenvalues()(1) - smear.eigenvalues()(0), length * length / 12, 0.1 * length * length / 12);
  EXPECT_NEAR(fast.total, still.total, 0.03 * still.total) << "the smear keeps the dot's light";
  EXPECT_LT((fast.mean - fast_at(1)).norm(), 0.2) << "centred on the frame's time";
}

// The right wing's outline as a ring around the target in the horizontal plane, and a probe (the last marker) at
// the ring's centre, lifted above it or below it.
std::vector<Point> MembraneScene() {
  std::vector<Point> points;
  const char* outline[] = {"shoulder_R", "elbow_R",  "wrist_R",  "D3_mcp_R", "D3_ip_R",
                           "D3_tip_R",   "D4_tip_R", "D5_tip_R", "foot_R",   "hip_R"};
  for (int i = 0; i < 10; ++i) {
    const double a = 2 * M_PI * i / 10;
    points.push_back({outline[i], kTarget + 0.15 * Eigen::Vector3d(std::cos(a), std::sin(a), 0)});
  }
  points.push_back({"probe", kTarget, true});
  return points;
}

TEST(FlightVideoRealism, AMarkerBehindAMembraneIsNeitherSeenNorDrawnAndInFrontOfItIsBoth) {
  const std::vector<Point> points = MembraneScene();
  const kinematics::Skeleton skeleton = PointSkeleton(points);
  const camera::Camera camera = OneCamera(70);  // from above
  const size_t probe = points.size() - 1;
  const VideoRenderOptions options = Clean();
  for (const double lift : {-0.1, 0.1}) {
    Flight flight = LiftFlight(1, 0);
    flight.q(0, 0) = lift;
    const std::vector<bool> seen = MarkersSeen(skeleton, flight, 0, camera, options);
    const Eigen::Vector2d px = camera.Project(kTarget + Eigen::Vector3d(0, 0, lift));
    const double grey = Grey(RenderFlightFrame(skeleton, flight, 0, kFps, camera, options, 1), px);
    const bool behind = lift < 0;
    EXPECT_EQ(seen[probe], !behind) << "lift " << lift;
    if (behind) {
      EXPECT_LT(grey, 120) << "the membrane's grey, no dot";
    } else {
      EXPECT_GT(grey, 200) << "the dot";
    }
    for (size_t m = 0; m < probe; ++m) EXPECT_TRUE(seen[m]) << "the membrane's own " << points[m].name;
    VideoRenderOptions no_occlusion = options;
    no_occlusion.realism.occlusion = false;
    EXPECT_TRUE(MarkersSeen(skeleton, flight, 0, camera, no_occlusion)[probe]);
  }
}

TEST(FlightVideoRealism, SeenMarkerPixelsAreTheExactPixelsWhereSeenAndNanElsewhere) {
  const std::vector<Point> points = MembraneScene();
  const kinematics::Skeleton skeleton = PointSkeleton(points);
  Flight flight = LiftFlight(2, 0);
  flight.q(0, 0) = -0.1;  // behind the membrane
  flight.q(1, 0) = 0.1;   // in front of it
  const std::vector<camera::Camera> cameras = {OneCamera(70), OneCamera(60)};
  const camera::PointTracks2d tracks = SeenMarkerPixels(skeleton, flight, cameras, {});
  const camera::MarkerIndex probe(static_cast<int>(points.size()) - 1);
  for (int k = 0; k < 2; ++k) {
    const camera::Camera& camera = cameras[static_cast<size_t>(k)];
    const camera::CameraIndex c(k);
    EXPECT_TRUE(tracks.Get(camera::FrameIndex(0), probe, c).hasNaN());
    EXPECT_EQ(tracks.Get(camera::FrameIndex(1), probe, c), camera.Project(kTarget + Eigen::Vector3d(0, 0, 0.1)));
    for (int m = 0; m < probe.value; ++m) {
      EXPECT_EQ(tracks.Get(camera::FrameIndex(0), camera::MarkerIndex(m), c),
                camera.Project(points[static_cast<size_t>(m)].x));
    }
  }
}

TEST(FlightVideoRealism, DistractorsAreBrightSpotsThatOneSeedPlacesAndMoves) {
  const kinematics::Skeleton nothing = PointSkeleton({});
  const camera::Camera camera = OneCamera(10);
  VideoRenderOptions options = Clean();
  options.realism.static_distractors = 5;
  options.realism.moving_distractors = 2;
  options.realism.exposure_s = 0;
  const Flight flight = LiftFlight(61, 0);
  const std::vector<Distractor> spots =
      MakeDistractors(options.realism, camera, options.marker_radius_px, options.seed);
  ASSERT_EQ(spots.size(), 7u);
  for (const int f : {0, 60}) {
    const cv::Mat image = RenderFlightFrame(nothing, flight, f, kFps, camera, options, 1);
    for (const Distractor& d : spots) {
      const std::vector<Eigen::Vector2d> at = DistractorPath(d, f / kFps, 0, camera.image_size());
      ASSERT_EQ(at.size(), 1u);
      EXPECT_GT(Grey(image, at[0]), 150) << "frame " << f;
    }
    cv::Mat grey, bright;
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    cv::threshold(grey, bright, 100, 255, cv::THRESH_BINARY);
    cv::Mat labels;
    EXPECT_EQ(cv::connectedComponents(bright, labels) - 1, 7) << "seven spots and nothing else, frame " << f;
  }
  // A moving spot has moved on by its velocity, up to whole image sizes (it wraps around); a static one stayed.
  EXPECT_NEAR(spots[5].velocity_px_per_s.norm(), options.realism.distractor_speed_px_per_s, 1e-9);
  const Eigen::Vector2d wraps =
      (DistractorPath(spots[5], 0.5, 0, camera.image_size())[0] - spots[5].start_px - 0.5 * spots[5].velocity_px_per_s)
          .cwiseQuotient(Eigen::Vector2d(camera.image_size().width, camera.image_size().height));
  EXPECT_NEAR(wraps.x(), std::round(wraps.x()), 1e-9);
  EXPECT_NEAR(wraps.y(), std::round(wraps.y()), 1e-9);
  EXPECT_EQ(DistractorPath(spots[0], 0.5, 0, camera.image_size())[0], spots[0].start_px);
  const cv::Mat once = RenderFlightFrame(nothing, flight, 7, kFps, camera, options, 7);
  const cv::Mat again = RenderFlightFrame(nothing, flight, 7, kFps, camera, options, 7);
  EXPECT_EQ(cv::norm(once, again, cv::NORM_INF), 0) << "deterministic";
  options.seed = 2;
  EXPECT_GT(cv::norm(once, RenderFlightFrame(nothing, flight, 7, kFps, camera, options, 7), cv::NORM_INF), 100)
      << "another seed, other places";
}

TEST(FlightVideoRealism, DotsCloserThanADiameterMergeIntoOneBlobThatAddsTheirLight) {
  const camera::Camera camera = OneCamera(10);
  VideoRenderOptions options = Clean();
  options.realism.dot_light_grey = 120;  // below saturation, so the light adds exactly
  const Flight flight = LiftFlight(1, 0);
  const double metres_per_px = options.realism.reference_depth_m / 700;  // the rig's focal length
  const auto render = [&](double apart_px) {
    const Eigen::Vector3d offset(0, apart_px * metres_per_px / 2, 0);
    const kinematics::Skeleton pair = PointSkeleton({{"a", kTarget - offset}, {"b", kTarget + offset}});
    return RenderFlightFrame(pair, flight, 0, kFps, camera, options, 1);
  };
  const Eigen::Vector2d centre = camera.Project(kTarget);
  const Eigen::Matrix2d gate = 36 * Eigen::Matrix2d::Identity();  // 6 px
  const double chi2 = math::ChiSquareTwoDof(0.99);
  const video::BlobOptions blob_options{.min_contrast = 10};
  const double diameter = 2 * options.marker_radius_px;
  const cv::Mat merged = render(0.8 * diameter);
  const std::vector<video::BlobCandidate> one = video::FindBlobs(merged, centre, gate, chi2, blob_options);
  ASSERT_EQ(one.size(), 1u) << "one blob";
  EXPECT_LT((one[0].centroid_px - centre).norm(), 0.3) << "centred between the two";
  EXPECT_EQ(video::FindBlobs(render(4 * diameter), centre, gate, chi2, blob_options).size(), 2u) << "apart: two";
  const double apart = MeasureLight(render(16), centre, 20, options.background_grey).total;
  EXPECT_NEAR(MeasureLight(merged, centre, 20, options.background_grey).total, apart, 0.01 * apart)
      << "the two dots' light, as when they are apart";
}

}  // namespace
}  // namespace chiro::synth
