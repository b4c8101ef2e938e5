find_package(benchmark REQUIRED)
add_executable(chiro_bench filter_bench.cpp gpdm_bench.cpp blob_search_bench.cpp auto_label_bench.cpp render_bench.cpp
  next_best_click_bench.cpp light_detection_bench.cpp selfcal_bench.cpp ../calib/light_scene.cpp
  ../support/test_data.cpp ../support/labelling.cpp)
target_include_directories(chiro_bench PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(chiro_bench PRIVATE CHIRO_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
target_link_libraries(chiro_bench PRIVATE chiro::calib chiro::export chiro::labelling chiro::gpdm chiro::io chiro::filter
  chiro::synth chiro::video chiro::kinematics chiro::camera chiro::util benchmark::benchmark chiro_warnings)
