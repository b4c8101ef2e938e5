# Self-calibration from a moving light (docs/calibration.md). Ceres stays private:
# nothing above this module sees its headers.
chiro_add_module(calib
  SOURCES light_points.cpp mcsc_points.cpp
  DEPS chiro::camera chiro::math chiro::util Eigen3::Eigen)
target_link_libraries(chiro_calib PRIVATE Ceres::ceres)
