#include "tests/calib/light_scene.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "core/util/statistics.h"

namespace chiro::test {

LightScene MakeLightScene(std::vector<camera::Camera> cameras, const LightSceneOptions& options) {
  LightScene scene;
  scene.cameras = std::move(cameras);
  const int n = static_cast<int>(scene.cameras.size());
  scene.points = calib::LightPoints::Empty(n, options.frames);
  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> cube(-options.half_width_m, options.half_width_m);
  std::uniform_real_distribution<double> unit(0, 1);
  std::normal_distribution<double> noise(0, options.noise_px);
  const Eigen::Vector3d target(0, 0, 1.5);  // the synthetic rig's default target
  for (int c = 0; c < n; ++c) {
    scene.points.cameras[c] = scene.cameras[c].name();
    scene.points.sizes[c] = scene.cameras[c].image_size();
  }
  for (int f = 0; f < options.frames; ++f) {
    const Eigen::Vector3d x = target + Eigen::Vector3d(cube(rng), cube(rng), cube(rng));
    scene.light.push_back(x);
    for (int c = 0; c < n; ++c) {
      const camera::Camera& cam = scene.cameras[c];
      const Eigen::Vector2d exact = cam.Project(x);
      const Eigen::Vector2d px = exact + Eigen::Vector2d(noise(rng), noise(rng));
      // Strong barrel distortion folds points far outside the view back into the image: those are not seen.
      const bool unfolded = (cam.Undistort(exact) - cam.ProjectLinear(x)).norm() < 1e-3;
      const bool inside = cam.Depth(x) > 0 && unfolded && px.x() >= 0 && px.y() >= 0 &&
                          px.x() <= cam.image_size().width - 1 && px.y() <= cam.image_size().height - 1;
      if (!inside || unit(rng) < options.missing_fraction) continue;
      scene.points.u(c, f) = px.x();
      scene.points.v(c, f) = px.y();
    }
  }
  return scene;
}

RigErrors CompareRig(const camera::Calibration& calibration, const std::vector<camera::Camera>& truth) {
  std::vector<std::pair<const camera::Camera*, const camera::Camera*>> pairs;  // solved, true
  for (const camera::Camera& solved : calibration.cameras) {
    for (const camera::Camera& t : truth) {
      if (t.name() == solved.name()) pairs.emplace_back(&solved, &t);
    }
  }
  RigErrors errors;
  errors.cameras = static_cast<int>(pairs.size());
  if (pairs.size() < 3) return errors;
  Eigen::Matrix3Xd solved_centres(3, pairs.size()), true_centres(3, pairs.size());
  for (size_t i = 0; i < pairs.size(); ++i) {
    solved_centres.col(i) = pairs[i].first->Centre();
    true_centres.col(i) = pairs[i].second->Centre();
  }
  const Eigen::Matrix4d similarity = Eigen::umeyama(solved_centres, true_centres, true);
  const Eigen::Matrix3d rotation = similarity.topLeftCorner<3, 3>() / similarity.block<3, 1>(0, 0).norm();
  std::vector<double> centre, angle;
  for (size_t i = 0; i < pairs.size(); ++i) {
    const camera::Camera& solved_camera = *pairs[i].first;
    const camera::Camera& t = *pairs[i].second;
    const camera::PinholeParameters solved = *solved_camera.Decompose();
    centre.push_back(((similarity * solved_centres.col(i).homogeneous()).head<3>() - true_centres.col(i)).norm());
    const camera::PinholeParameters truth_pinhole = *t.Decompose();
    angle.push_back(AngleBetweenDeg(rotation * solved.cam_from_world.linear().transpose(),
                                    truth_pinhole.cam_from_world.linear().transpose()));
    errors.max_focal_relative =
        std::max(errors.max_focal_relative, std::abs(solved.K(0, 0) / truth_pinhole.K(0, 0) - 1));
    if (t.lens() && solved_camera.lens() && t.lens()->coefficients().k1 != 0) {
      const double k1_true = t.lens()->coefficients().k1;
      errors.max_k1_relative = std::max(
          errors.max_k1_relative, std::abs(solved_camera.lens()->coefficients().k1 - k1_true) / std::abs(k1_true));
    }
  }
  errors.max_centre = *std::max_element(centre.begin(), centre.end());
  errors.max_angle_deg = *std::max_element(angle.begin(), angle.end());
  errors.median_centre = util::Median(centre);
  errors.median_angle_deg = util::Median(angle);
  return errors;
}

double AngleBetweenDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle() * 180 / std::numbers::pi;
}

}  // namespace chiro::test
