# Reusable Qt 6 views: they know core types but never the application
# (docs/architecture.md). Built only with CHIRO_GUI=ON.
# VTK without its Qt module (Qt 5 in Debian) and MPI's C component first: see docs/platform.md.
find_package(MPI COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore FiltersSources RenderingCore
  RenderingOpenGL2 RenderingFreeType RenderingUI InteractionStyle)

add_library(chiro_widgets STATIC
  image_adjust.cpp marker_style.cpp
  camera_tile.cpp camera_grid.cpp timeline_strip.cpp marker_list.cpp
  vtk_view.cpp vtk_layers.cpp skeleton_view.cpp latent_view.cpp chart_plot.cpp angle_plot.cpp residual_scatter.cpp residual_strip.cpp
  light_path_view.cpp camera_residual_chart.cpp)
add_library(chiro::widgets ALIAS chiro_widgets)
set_target_properties(chiro_widgets PROPERTIES AUTOMOC ON)
target_include_directories(chiro_widgets PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(chiro_widgets PUBLIC chiro::camera Qt6::Widgets Qt6::OpenGL Qt6::Charts Eigen3::Eigen opencv_core
  opencv_imgproc PRIVATE ${VTK_LIBRARIES} chiro_warnings)
# Registers VTK's OpenGL and FreeType implementations (else the render window factory is empty).
vtk_module_autoinit(TARGETS chiro_widgets MODULES ${VTK_LIBRARIES})
