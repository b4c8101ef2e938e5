find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary for the whole suite keeps link time low on 2-core machines;
# ctest still sees every test case.
add_executable(chiro_tests
  support/scene.cpp
  support/test_data.cpp
  support/eigen_matchers.cpp
  support/finite_differences.cpp
  support/labelling.cpp
  support/test_main.cpp
  support/support_test.cpp
  util/natural_sort_test.cpp
  util/parallel_for_test.cpp
  math/confidence_ellipse_test.cpp
  math/assignment_test.cpp
  util/check_test.cpp
  util/field_check_test.cpp
  options/options_check_test.cpp
  camera/lens_distortion_test.cpp
  camera/camera_test.cpp
  camera/batch_projector_test.cpp
  camera/triangulation_test.cpp
  camera/epipolar_test.cpp
  camera/calibration_formats_test.cpp
  calib/mcsc_points_test.cpp
  calib/light_detection_test.cpp
  calib/light_scene.cpp
  calib/bundle_residual_test.cpp
  calib/euclidean_upgrade_test.cpp
  calib/self_calibration_test.cpp
  camera/calibration_writers_test.cpp
  calib/metric_alignment_test.cpp
  calib/selfcal_report_test.cpp
  calib/kept_camera_centres_test.cpp
  kinematics/skeleton_test.cpp
  kinematics/wing_membranes_test.cpp
  io/dltdv_points_test.cpp
  io/mocap_amc_test.cpp
  io/marker_export_test.cpp
  export/reprojection_residuals_test.cpp
  export/flight_gpdm_test.cpp
  tracking/estimator_settings_test.cpp
  tracking/start_fit_test.cpp
  filter/unscented_update_test.cpp
  filter/estimator_test.cpp
  filter/rotation_prior_test.cpp
  filter/gpdm_prior_test.cpp
  filter/joint_limits_test.cpp
  filter/periodic_prior_test.cpp
  filter/smoother_test.cpp
  gpdm/objective_test.cpp
  gpdm/trainer_test.cpp
  gpdm/prediction_test.cpp
  gpdm/lbfgs_failure_test.cpp
  gpdm/latent_phase_test.cpp
  gpdm/reference_fit_test.cpp
  labelling/labelling_session_test.cpp
  labelling/online_prior_test.cpp
  labelling/camera_proposals_test.cpp
  labelling/cross_view_check_test.cpp
  labelling/auto_label_test.cpp
  labelling/auto_label_hidden_test.cpp
  labelling/wing_occlusion_test.cpp
  labelling/label_policy_test.cpp
  labelling/next_best_click_test.cpp
  session/project_test.cpp
  demo/demo_project_test.cpp
  video/frame_source_test.cpp
  video/frame_allocator_test.cpp
  video/blob_centroid_test.cpp
  video/blob_search_test.cpp
  synth/flight_video_test.cpp
  synth/flight_video_realism_off_test.cpp
  synth/flight_video_realism_test.cpp
  synth/h264_writer_test.cpp
  synth/sensor_noise_test.cpp
  synth/calibration_video_test.cpp
  cli/cli_run.cpp
  cli/chiro_cli_test.cpp
  cli/input_traps_test.cpp
  cli/option_errors_test.cpp
  cli/selfcal_cli_test.cpp
  cli/smooth_cli_test.cpp
  cli/synth_calibration_video_test.cpp
  cli/selfcal_videos_cli_test.cpp)
target_include_directories(chiro_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(chiro_tests PRIVATE chiro::demo chiro::tracking chiro::export chiro::session chiro::video chiro::io chiro::labelling chiro::filter chiro::gpdm chiro::synth chiro::kinematics chiro::calib chiro::camera chiro::math chiro::util
  GTest::gtest GTest::gmock nlohmann_json::nlohmann_json chiro_warnings)
# The CLI tests run the real chiro executable; real data files are in tests/data (its README).
target_compile_definitions(chiro_tests PRIVATE CHIRO_CLI_PATH="$<TARGET_FILE:chiro>"
  CHIRO_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
add_dependencies(chiro_tests chiro)
gtest_discover_tests(chiro_tests DISCOVERY_TIMEOUT 60)

# The workbench, driven like a person would under Xvfb: every test case runs
# through xvfb-run (the target's emulator), so no display needs to exist.
if(CHIRO_GUI)
  add_executable(chiro_gui_tests
    gui/gui_test_main.cpp
    gui/gui_test_support.cpp
    gui/workbench_test.cpp
    gui/skeleton_dock_test.cpp
    gui/tuning_dock_test.cpp
    gui/guidance_prior_test.cpp
    gui/smooth_run_test.cpp
    gui/residual_plots_test.cpp
    gui/gpdm_dock_test.cpp
    gui/background_job_test.cpp
    gui/document_saves_test.cpp
    gui/process_test.cpp
    gui/follow_the_bat_test.cpp
    gui/auto_label_test.cpp
    gui/selfcal_wizard_test.cpp
    widgets/camera_tile_test.cpp
    widgets/skeleton_view_test.cpp
    support/scene.cpp)
  target_include_directories(chiro_gui_tests PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(chiro_gui_tests PRIVATE chiro_gui chiro::demo chiro::synth chiro::session Qt6::Test GTest::gtest
    chiro_warnings)
  target_compile_definitions(chiro_gui_tests PRIVATE CHIROTRACK_PATH="$<TARGET_FILE:chirotrack>")
  add_dependencies(chiro_gui_tests chirotrack)
  set_target_properties(chiro_gui_tests PROPERTIES CROSSCOMPILING_EMULATOR "xvfb-run;-a;-s;-screen 0 1920x1080x24")
  gtest_discover_tests(chiro_gui_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
