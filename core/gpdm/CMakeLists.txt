chiro_add_module(gpdm
  SOURCES model.cpp objective.cpp
  DEPS chiro::util Eigen3::Eigen)
