# asl-studio: the desktop application.
qt_add_executable(asl-studio
  main.cpp
  main_window.cpp
  main_window.h
)
target_include_directories(asl-studio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(asl-studio PRIVATE asl::common asl::sim Qt6::Widgets Qt6::Charts)
asl_set_warnings(asl-studio)
