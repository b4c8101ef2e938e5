# Self-calibration from a moving light (docs/calibration.md). Ceres stays private:
# nothing above this module sees its headers.
chiro_add_module(calib
  SOURCES light_points.cpp mcsc_points.cpp light_frame.cpp light_detection.cpp grey_video.cpp
    light_observations.cpp projective_geometry.cpp projective_ransac.cpp projective_reconstruction.cpp
    euclidean_upgrade.cpp bundle_adjustment.cpp light_triangulation.cpp outliers.cpp self_calibration.cpp
    metric_alignment.cpp selfcal_report.cpp camera_centres_file.cpp
  DEPS chiro::video chiro::camera chiro::math chiro::util Eigen3::Eigen opencv_core nlohmann_json::nlohmann_json)
# imgproc for the light's grey images and connected components; libav decodes the videos' luma (grey_video.h).
target_link_libraries(chiro_calib PRIVATE Ceres::ceres opencv_imgproc PkgConfig::LIBAV)
