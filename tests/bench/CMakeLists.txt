find_package(benchmark REQUIRED)
add_executable(chiro_bench filter_bench.cpp)
target_include_directories(chiro_bench PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(chiro_bench PRIVATE chiro::filter chiro::synth chiro::kinematics chiro::camera chiro::util
  benchmark::benchmark chiro_warnings)
