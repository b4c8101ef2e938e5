chiro_add_module(math
  SOURCES rotation.cpp confidence_ellipse.cpp assignment.cpp
  DEPS chiro::util Eigen3::Eigen)
