# asl-figures: the figures of docs/RESULTS.md drawn from run folders with the app's PlotWidget.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Svg)
add_library(asl_figures_data STATIC run_curves.cpp run_curves.h)
target_include_directories(asl_figures_data PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(asl_figures_data PUBLIC asl::common)
asl_set_warnings(asl_figures_data)

qt_add_executable(asl-figures figures_main.cpp)
target_link_libraries(asl-figures PRIVATE asl_figures_data asl::gui)
set_target_properties(asl-figures PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/app")
asl_set_warnings(asl-figures)
