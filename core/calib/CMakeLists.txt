# Self-calibration from a moving light (docs/calibration.md). Ceres stays private:
# nothing above this module sees its headers.
chiro_add_module(calib
  SOURCES light_points.cpp metric_alignment.cpp selfcal_report.cpp camera_centres_file.cpp
  DEPS chiro::camera chiro::math chiro::util Eigen3::Eigen nlohmann_json::nlohmann_json)
target_link_libraries(chiro_calib PRIVATE Ceres::ceres)
