# Reusable Qt 6 views: they know core types but never the application
# (docs/architecture.md). Built only with CHIRO_GUI=ON.
add_library(chiro_widgets STATIC
  overlay_geometry.cpp image_adjust.cpp marker_style.cpp
  camera_tile.cpp camera_grid.cpp timeline_strip.cpp marker_list.cpp)
add_library(chiro::widgets ALIAS chiro_widgets)
set_target_properties(chiro_widgets PROPERTIES AUTOMOC ON)
target_include_directories(chiro_widgets PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(chiro_widgets PUBLIC chiro::session Qt6::Widgets Eigen3::Eigen opencv_core opencv_imgproc
  PRIVATE chiro_warnings)
