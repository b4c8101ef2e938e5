// Scale and axes for a self-calibration: the moving light alone fixes the cameras
// and its points only up to a similarity (docs/calibration.md, "Scale and axes").
//
// Each reference gives part of the similarity x' = s R x + t that takes the solved
// world to a metric, axis-aligned one:
//   * a known length between pairs of points (a wand's two ends, two labelled points): s;
//   * points on the floor (a plane fit, its normal becomes +z, the cameras above it)
//     or a plumb line (top to bottom is -z): R, and the origin on the floor / the plumb's foot;
//   * camera centres measured on site (MultiCamSelfCal's Align-Existing): s, R and t at once
//     (Umeyama's least-squares similarity), with the residual per camera.
// Without a length the result stays up to a similarity (Calibration::up_to_similarity).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/calibration.h"
#include "core/camera/similarity.h"
#include "core/util/expected.h"

namespace chiro::calib {

struct WandScale {
  double scale = 1;          // the known length over the mean reconstructed one
  double mean_length = 0;    // reconstructed, in the solved world's units
  double std_length = 0;     // of the reconstructed lengths
  double score_percent = 0;  // 100 std / mean, easyWand's wand score
  int pairs = 0;
};
// a.col(i) and b.col(i) are the two ends of pair i; length > 0 in the unit wanted (metres).
util::Expected<WandScale> ScaleFromWand(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b, double length);

struct FloorPlane {
  Eigen::Vector3d centroid;
  Eigen::Vector3d up;       // unit normal, on the cameras' side
  double rms_distance = 0;  // of the points from the plane
};
// At least 3 points not on one line; `camera_centres` (3 x cameras) decide which side is up.
util::Expected<FloorPlane> FitFloor(const Eigen::Matrix3Xd& floor_points, const Eigen::Matrix3Xd& camera_centres);

struct CentreAlignment {
  camera::Similarity similarity;  // solved centres -> measured ones
  std::vector<double> residuals;  // per camera, distance after alignment, measured units
  double rms = 0;
};
// Columns camera for camera; at least 3 centres not on one line.
util::Expected<CentreAlignment> AlignToCentres(const Eigen::Matrix3Xd& solved, const Eigen::Matrix3Xd& measured);

// What the user measured, in the solved world's coordinates (points) or metres.
struct MetricReferences {
  Eigen::Matrix3Xd wand_a, wand_b;                                   // pairs of points a known length apart
  double wand_length = 0;                                            // > 0 when a wand is given
  Eigen::Matrix3Xd floor;                                            // points on the floor
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> plumb;  // top, bottom
  Eigen::Matrix3Xd camera_centres;                                   // measured, 3 x cameras in the calibration's order
};

struct MetricAlignment {
  camera::Similarity similarity;
  bool metric = false;  // a length was known: the world is in metres
  std::string axes;     // "floor", "plumb line", "camera centres" or "as solved"
  std::optional<WandScale> wand;
  std::optional<FloorPlane> floor;
  std::optional<CentreAlignment> centres;
};

// The similarity the references give. Camera centres fix everything and exclude the
// others; a floor and a plumb line both give the vertical, so only one of them.
util::Expected<MetricAlignment> AlignMetric(const camera::Calibration& calibration, const MetricReferences& references);

// The solved points of the given frames (0-based columns of the light's points), in
// that order; `what` names the option in the error for a frame without a point.
util::Expected<Eigen::Matrix3Xd> PointsOfFrames(const Eigen::Matrix3Xd& points, const std::vector<int>& point_frames,
                                                const std::vector<int>& frames, const std::string& what);

// Moves the cameras and points by the alignment's similarity; marks the calibration
// up to a similarity unless the alignment is metric, and notes what was applied.
void ApplyAlignment(const MetricAlignment& alignment, camera::Calibration& calibration, Eigen::Matrix3Xd& points);

}  // namespace chiro::calib
