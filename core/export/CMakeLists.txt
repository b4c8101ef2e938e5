chiro_add_module(export
  SOURCES project_export.cpp reprojection_residuals.cpp flight_gpdm.cpp
  DEPS chiro::session chiro::io chiro::kinematics chiro::camera chiro::gpdm chiro::math chiro::util Eigen3::Eigen nlohmann_json::nlohmann_json)
