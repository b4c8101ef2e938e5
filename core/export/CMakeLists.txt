chiro_add_module(export
  SOURCES project_export.cpp reprojection_residuals.cpp
  DEPS chiro::session chiro::io chiro::kinematics chiro::camera chiro::util Eigen3::Eigen)
