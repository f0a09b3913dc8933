# asl-studio: the desktop application. Everything but main() is in asl_gui so that the Qt Test
# suites in tests/app link the same code.
find_package(Qt6 6.4 REQUIRED COMPONENTS Svg)

qt_add_library(asl_gui STATIC
  about.cpp
  about.h
  edit_commands.cpp
  edit_commands.h
  icons.cpp
  icons.h
  main_window.cpp
  main_window.h
  palette_panel.cpp
  palette_panel.h
  properties_panel.cpp
  properties_panel.h
  scene_geometry.h
  scene_items.cpp
  scene_items.h
  screenshots.cpp
  screenshots.h
  user_prompts.cpp
  user_prompts.h
  world_document.cpp
  world_document.h
  world_scene.cpp
  world_scene.h
  world_view.cpp
  world_view.h
)
add_library(asl::gui ALIAS asl_gui)
# the live parts (Active SLAM worker, map / camera / plot panels) need app_core (rl, mapping)
if(TARGET asl::app_core)
  target_sources(asl_gui PRIVATE
    ../core/active_slam_worker.cpp
    ../core/active_slam_worker.h
    ../core/training_worker.cpp
    ../core/training_worker.h
    camera_panel.cpp
    camera_panel.h
    live_controller.cpp
    live_controller.h
    map_panel.cpp
    map_panel.h
    plots/plot_widget.cpp
    plots/plot_widget.h
    train_controller.cpp
    train_controller.h
    train_dialogs.cpp
    train_dialogs.h
    view3d_panel.cpp
    view3d_panel.h
  )
  target_link_libraries(asl_gui PUBLIC asl::app_core)
  target_compile_definitions(asl_gui PUBLIC ASL_GUI_LIVE=1)
endif()
target_include_directories(asl_gui PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(asl_gui PRIVATE ASL_VERSION="${PROJECT_VERSION}")
target_link_libraries(asl_gui PUBLIC asl::common asl::sim Qt6::Widgets Qt6::Svg)
qt_add_resources(asl_gui asl_gui_resources
  PREFIX "/"
  BASE "${PROJECT_SOURCE_DIR}/resources"
  FILES
    "${PROJECT_SOURCE_DIR}/resources/icons/app.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/bin.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/box.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/cabinet.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/column.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/copy.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/cut.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/delete.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/fit.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/grid.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/new.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/open.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/paste.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/pedestrian.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/redo.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/robot.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/save.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/select.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/undo.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/wall.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/zoom_in.svg"
    "${PROJECT_SOURCE_DIR}/resources/icons/zoom_out.svg"
)
asl_set_warnings(asl_gui)

qt_add_executable(asl-studio
  main.cpp
)
target_link_libraries(asl-studio PRIVATE asl::gui)
# the bundled worlds: simple.json is opened when no world is given, complex.json is shown in
# the screenshots
target_compile_definitions(asl-studio PRIVATE ASL_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
# beside the asl command: build/<preset>/app/asl-studio
set_target_properties(asl-studio PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/app")
asl_set_warnings(asl-studio)
