configure_file(version.h.in ${CMAKE_BINARY_DIR}/generated/app/cli/version.h @ONLY)
add_executable(chiro main.cpp cli_support.cpp skeleton_command.cpp calib_command.cpp calib_selfcal_command.cpp
  triangulate_command.cpp
  demo_command.cpp experiment_command.cpp synth_command.cpp track_command.cpp gpdm_command.cpp mocap_command.cpp
  bench_command.cpp bench_annotate_command.cpp annotate_on_pixels.cpp project_command.cpp project_export_command.cpp
  track_support.cpp render_flags.cpp)
target_include_directories(chiro PRIVATE ${CMAKE_BINARY_DIR}/generated ${CMAKE_SOURCE_DIR})
target_link_libraries(chiro PRIVATE chiro::tracking chiro::export chiro::session chiro::video chiro::io chiro::labelling chiro::gpdm chiro::filter chiro::synth chiro::kinematics chiro::calib chiro::camera CLI11::CLI11
  nlohmann_json::nlohmann_json fmt::fmt chiro_warnings)
