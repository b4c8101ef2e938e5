chiro_add_module(labelling
  SOURCES labelling_session.cpp simulated_annotator.cpp
  DEPS chiro::filter chiro::camera chiro::kinematics chiro::util Eigen3::Eigen)
