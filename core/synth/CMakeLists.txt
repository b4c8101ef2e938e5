chiro_add_module(synth
  SOURCES camera_rig.cpp flight.cpp observations.cpp flight_video.cpp h264_writer.cpp render_realism.cpp
    dot_light.cpp sensor_noise.cpp distractors.cpp membrane_occlusion.cpp bat_view.cpp calibration_video.cpp
  DEPS chiro::camera chiro::kinematics chiro::math chiro::util Eigen3::Eigen opencv_core opencv_imgproc opencv_videoio PkgConfig::LIBAV)
