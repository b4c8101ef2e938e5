#include "core/calib/metric_alignment.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "core/util/text.h"

namespace chiro::calib {
namespace {

using util::Error;

// The singular values of the points about their centroid, largest first: their spread along three axes.
Eigen::Vector3d Spread(const Eigen::Matrix3Xd& points) {
  const Eigen::Matrix3Xd centred = points.colwise() - points.rowwise().mean();
  return Eigen::JacobiSVD<Eigen::Matrix3Xd>(centred).singularValues();
}

// Points spread across a line by less than this fraction of their spread along it are taken as on the line.
constexpr double kCollinearRatio = 1e-2;

Eigen::Matrix3Xd Centres(const camera::Calibration& calibration) {
  Eigen::Matrix3Xd centres(3, static_cast<Eigen::Index>(calibration.cameras.size()));
  for (size_t k = 0; k < calibration.cameras.size(); ++k) {
    centres.col(static_cast<Eigen::Index>(k)) = calibration.cameras[k].Centre();
  }
  return centres;
}

// The rotation taking `up` to +z and the origin to `origin`, after scaling by `scale`.
camera::Similarity Levelled(double scale, const Eigen::Vector3d& up, const Eigen::Vector3d& origin) {
  const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(up, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return {scale, R, -scale * R * origin};
}

util::Status CheckCombination(const MetricReferences& r) {
  const bool centres = r.camera_centres.cols() > 0, wand = r.wand_length > 0 || r.wand_a.cols() > 0;
  const bool floor = r.floor.cols() > 0, plumb = r.plumb.has_value();
  if (centres && (wand || floor || plumb)) {
    return Error{"measured camera centres fix the scale and the axes: give no wand, floor or plumb line with them"};
  }
  if (floor && plumb) return Error{"a floor and a plumb line both give the vertical: give one of them"};
  return util::Ok{};
}

}  // namespace

util::Expected<WandScale> ScaleFromWand(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b, double length) {
  if (!(length > 0) || !std::isfinite(length)) {
    return Error{"the wand length must be positive (is " + util::FormatDouble(length) + ")"};
  }
  if (a.cols() == 0 || a.cols() != b.cols()) {
    return Error{"the wand needs pairs of points: " + std::to_string(a.cols()) + " first ends and " +
                 std::to_string(b.cols()) + " second ends"};
  }
  const Eigen::ArrayXd lengths = (a - b).colwise().norm().transpose().array();
  WandScale wand;
  wand.pairs = static_cast<int>(lengths.size());
  wand.mean_length = lengths.mean();
  if (!(wand.mean_length > 0) || !std::isfinite(wand.mean_length)) {
    return Error{"the wand's ends are reconstructed at one point (mean length " + util::FormatDouble(wand.mean_length) +
                 "): no scale can come from it"};
  }
  const double n = static_cast<double>(lengths.size());
  wand.std_length = n > 1 ? std::sqrt((lengths - wand.mean_length).square().sum() / (n - 1)) : 0.0;
  wand.scale = length / wand.mean_length;
  wand.score_percent = 100 * wand.std_length / wand.mean_length;
  return wand;
}

util::Expected<FloorPlane> FitFloor(const Eigen::Matrix3Xd& floor_points, const Eigen::Matrix3Xd& camera_centres) {
  if (floor_points.cols() < 3) {
    return Error{"a floor needs at least 3 points, not on one line (" + std::to_string(floor_points.cols()) +
                 " given)"};
  }
  if (!floor_points.allFinite()) return Error{"a floor point is not finite"};
  const Eigen::Vector3d spread = Spread(floor_points);
  if (!(spread(1) > kCollinearRatio * spread(0))) {
    return Error{"the floor points lie on one line (their spread across it is " +
                 util::FormatDouble(spread(0) > 0 ? spread(1) / spread(0) : 0) +
                 " of that along it): the floor's tilt about that line is unknown"};
  }
  FloorPlane floor;
  floor.centroid = floor_points.rowwise().mean();
  const Eigen::Matrix3Xd centred = floor_points.colwise() - floor.centroid;
  const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred, Eigen::ComputeFullU);
  floor.up = svd.matrixU().col(2);
  floor.rms_distance = svd.singularValues()(2) / std::sqrt(static_cast<double>(floor_points.cols()));
  // The cameras look down at the floor: their mean lies on the up side.
  const Eigen::Vector3d cameras = camera_centres.rowwise().mean();
  if ((cameras - floor.centroid).dot(floor.up) < 0) floor.up = -floor.up;
  return floor;
}

util::Expected<CentreAlignment> AlignToCentres(const Eigen::Matrix3Xd& solved, const Eigen::Matrix3Xd& measured) {
  if (solved.cols() != measured.cols()) {
    return Error{std::to_string(measured.cols()) + " measured camera centres for " + std::to_string(solved.cols()) +
                 " cameras: give one per camera, in the calibration's order"};
  }
  if (measured.cols() < 3) {
    return Error{"aligning to measured camera centres needs at least 3 of them (" + std::to_string(measured.cols()) +
                 " given)"};
  }
  if (!measured.allFinite()) return Error{"a measured camera centre is not finite"};
  for (const Eigen::Matrix3Xd* centres : {&solved, &measured}) {
    const Eigen::Vector3d spread = Spread(*centres);
    if (!(spread(1) > kCollinearRatio * spread(0))) {
      return Error{std::string(centres == &solved ? "the solved" : "the measured") +
                   " camera centres lie on one line: the rotation about it is unknown"};
    }
  }
  // Dynamic sizes: Eigen's fixed 3-vector path trips g++ 12's array-bounds warning with AVX.
  const Eigen::MatrixXd T = Eigen::umeyama(Eigen::MatrixXd(solved), Eigen::MatrixXd(measured), /*with_scaling=*/true);
  CentreAlignment alignment;
  alignment.similarity.scale = T.block(0, 0, 3, 1).norm();
  alignment.similarity.rotation = T.topLeftCorner(3, 3) / alignment.similarity.scale;
  alignment.similarity.translation = T.topRightCorner(3, 1);
  const Eigen::VectorXd residuals = (alignment.similarity.Apply(solved) - measured).colwise().norm().transpose();
  alignment.residuals.assign(residuals.data(), residuals.data() + residuals.size());
  alignment.rms = std::sqrt(residuals.squaredNorm() / static_cast<double>(residuals.size()));
  return alignment;
}

util::Expected<MetricAlignment> AlignMetric(const camera::Calibration& calibration,
                                            const MetricReferences& references) {
  if (auto status = CheckCombination(references); !status) return status.error();
  MetricAlignment alignment;
  alignment.axes = "as solved";
  if (references.camera_centres.cols() > 0) {
    auto centres = AlignToCentres(Centres(calibration), references.camera_centres);
    if (!centres) return centres.error();
    alignment.similarity = centres->similarity;
    alignment.metric = true;
    alignment.axes = "camera centres";
    alignment.centres = std::move(*centres);
    return alignment;
  }
  double scale = 1;
  if (references.wand_length > 0 || references.wand_a.cols() > 0) {
    auto wand = ScaleFromWand(references.wand_a, references.wand_b, references.wand_length);
    if (!wand) return wand.error();
    scale = wand->scale;
    alignment.metric = true;
    alignment.wand = *wand;
  }
  alignment.similarity.scale = scale;
  if (references.floor.cols() > 0) {
    auto floor = FitFloor(references.floor, Centres(calibration));
    if (!floor) return floor.error();
    alignment.similarity = Levelled(scale, floor->up, floor->centroid);
    alignment.axes = "floor";
    alignment.floor = *floor;
  } else if (references.plumb) {
    const auto& [top, bottom] = *references.plumb;
    const Eigen::Vector3d up = top - bottom;
    if (!(up.norm() > 0)) return Error{"the plumb line's two points are at one place: it gives no direction"};
    alignment.similarity = Levelled(scale, up.normalized(), bottom);
    alignment.axes = "plumb line";
  }
  return alignment;
}

util::Expected<Eigen::Matrix3Xd> PointsOfFrames(const Eigen::Matrix3Xd& points, const std::vector<int>& point_frames,
                                                const std::vector<int>& frames, const std::string& what) {
  Eigen::Matrix3Xd chosen(3, static_cast<Eigen::Index>(frames.size()));
  for (size_t i = 0; i < frames.size(); ++i) {
    const auto found = std::find(point_frames.begin(), point_frames.end(), frames[i]);
    if (found == point_frames.end()) {
      return Error{what + ": frame " + std::to_string(frames[i] + 1) +
                   " has no solved point (the light was seen in fewer than 2 cameras, or rejected as an outlier)"};
    }
    chosen.col(static_cast<Eigen::Index>(i)) = points.col(found - point_frames.begin());
  }
  return chosen;
}

void ApplyAlignment(const MetricAlignment& alignment, camera::Calibration& calibration, Eigen::Matrix3Xd& points) {
  calibration.TransformWorld(alignment.similarity);
  points = alignment.similarity.Apply(points);
  calibration.up_to_similarity = !alignment.metric;
  const std::string scale = alignment.metric ? "in metres" : "up to a similarity (no known length: no unit)";
  calibration.notes.push_back("self-calibration: world " + scale + ", axes: " + alignment.axes);
}

}  // namespace chiro::calib
