chiro_add_module(filter
  SOURCES sigma_points.cpp unscented_update.cpp process_model.cpp marker_measurement.cpp estimator.cpp guidance.cpp track.cpp gpdm_prior.cpp gpdm_prior_training.cpp joint_limits.cpp periodic_prior.cpp smoother.cpp
  DEPS chiro::gpdm chiro::camera chiro::kinematics chiro::math chiro::util fmt::fmt Eigen3::Eigen)
