chiro_add_module(math
  SOURCES rotation.cpp
  DEPS chiro::util Eigen3::Eigen)
