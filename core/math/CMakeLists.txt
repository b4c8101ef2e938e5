chiro_add_module(math
  SOURCES rotation.cpp confidence_ellipse.cpp
  DEPS chiro::util Eigen3::Eigen)
