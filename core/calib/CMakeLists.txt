# Self-calibration from a moving light (docs/calibration.md). Ceres stays private:
# nothing above this module sees its headers.
chiro_add_module(calib
  SOURCES light_points.cpp light_observations.cpp projective_geometry.cpp projective_ransac.cpp
    projective_reconstruction.cpp euclidean_upgrade.cpp bundle_adjustment.cpp light_triangulation.cpp outliers.cpp
    self_calibration.cpp
  DEPS chiro::camera chiro::math chiro::util Eigen3::Eigen)
target_link_libraries(chiro_calib PRIVATE Ceres::ceres)
