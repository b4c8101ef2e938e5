chiro_add_module(gpdm
  SOURCES model.cpp objective.cpp trainer.cpp prediction.cpp
  DEPS chiro::util Eigen3::Eigen)
