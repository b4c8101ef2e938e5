chiro_add_module(camera
  SOURCES lens_distortion.cpp camera.cpp batch_projector.cpp triangulation.cpp point_tracks.cpp label_provenance.cpp calibration.cpp
          pinhole_export.cpp anipose_toml.cpp opencv_yaml.cpp dlt_csv.cpp mcsc.cpp mcsc_rad.cpp epipolar.cpp
  DEPS chiro::math chiro::util Eigen3::Eigen)
# OpenCV's FileStorage reads the YAML/XML calibrations; only core is linked (never highgui).
target_link_libraries(chiro_camera PRIVATE opencv_core tomlplusplus::tomlplusplus)
