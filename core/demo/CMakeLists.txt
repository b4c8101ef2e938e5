chiro_add_module(demo
  SOURCES demo_project.cpp
  DEPS chiro::session chiro::synth chiro::camera chiro::kinematics chiro::util)
