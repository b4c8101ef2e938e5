# Every dependency comes from Debian 12's packages; scripts/install-deps.sh installs them.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Only the OpenCV modules we use: opencv_highgui links Qt 5 and must never be linked.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
# Bundle adjustment of the self-calibration (core/calib).
find_package(Ceres 2.1 REQUIRED)
# libavcodec directly only to write videos with a chosen keyframe interval (core/synth/h264_writer.h).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)

# Helper: one library per core module, named chiro_<module>, linking only lower modules.
function(chiro_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(chiro_${name} STATIC ${ARG_SOURCES})
  add_library(chiro::${name} ALIAS chiro_${name})
  target_include_directories(chiro_${name} PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(chiro_${name} PUBLIC ${ARG_DEPS} PRIVATE chiro_warnings)
endfunction()
