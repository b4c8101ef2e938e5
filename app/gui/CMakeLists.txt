# The chirotrack workbench: a library (so the GUI tests drive the real window)
# and a small executable.
add_library(chiro_gui STATIC
  workbench_document.cpp label_command.cpp tile_overlays.cpp demo_builder.cpp main_window.cpp main_window_menus.cpp main_window_auto_label.cpp gui_benchmark.cpp new_project_dialog.cpp
  skeleton_scene_builder.cpp skeleton_dock.cpp tuning_dock.cpp plots_dock.cpp compared_runs.cpp
  background_job.cpp job_row.cpp latent_scene_builder.cpp gpdm_dock.cpp doc_tour.cpp guidance_prior.cpp
  guidance_prior_box.cpp bat_follower.cpp track_forward.cpp selfcal_wizard.cpp project_scratch_copy.cpp)
set_target_properties(chiro_gui PROPERTIES AUTOMOC ON)
target_include_directories(chiro_gui PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(chiro_gui PUBLIC chiro::widgets chiro::calib chiro::tracking chiro::export chiro::demo chiro::labelling chiro::session chiro::video
  chiro::camera Qt6::Widgets nlohmann_json::nlohmann_json PRIVATE chiro_warnings)

add_executable(chirotrack main.cpp)
target_compile_definitions(chirotrack PRIVATE CHIRO_VERSION="${PROJECT_VERSION}")
target_link_libraries(chirotrack PRIVATE chiro_gui chiro::util chiro_warnings)
