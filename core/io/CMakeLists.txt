chiro_add_module(io
  SOURCES dltdv_points.cpp csv_matrix.cpp mocap_amc.cpp mocap_bvh.cpp trc.cpp c3d.cpp
  DEPS chiro::camera chiro::util Eigen3::Eigen)
