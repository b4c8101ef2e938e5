chiro_add_module(gpdm
  SOURCES model.cpp objective.cpp trainer.cpp lbfgs_failure.cpp prediction.cpp model_file.cpp sampling.cpp latent_phase.cpp
  DEPS chiro::util Eigen3::Eigen)
target_link_libraries(chiro_gpdm PRIVATE nlohmann_json::nlohmann_json)
