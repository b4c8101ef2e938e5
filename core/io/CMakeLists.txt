chiro_add_module(io
  SOURCES dltdv_points.cpp
  DEPS chiro::camera chiro::util Eigen3::Eigen)
