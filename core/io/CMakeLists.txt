chiro_add_module(io
  SOURCES dltdv_points.cpp triangulate_tracks.cpp
  DEPS chiro::camera chiro::util Eigen3::Eigen)
