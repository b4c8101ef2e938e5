chiro_add_module(tracking
  SOURCES start_fit.cpp track_labels.cpp
  DEPS chiro::session chiro::filter chiro::kinematics chiro::camera chiro::util nlohmann_json::nlohmann_json Eigen3::Eigen)
