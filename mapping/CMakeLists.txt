# asl::mapping: Qt-free and sim-free. GMapping-style RBPF SLAM, occupancy grids, map files,
# log readers, metrics. Its inputs are its own plain structs (mapping/sensor_data.h).
add_library(mapping STATIC
  src/carmen_log.cpp
  src/frontier.cpp
  src/gmapping.cpp
  src/map_io.cpp
  src/metrics.cpp
  src/motion_model.cpp
  src/occupancy_grid.cpp
  src/pose2.cpp
  src/resampling.cpp
  src/scan_matcher.cpp
  src/slam_eval.cpp
)
add_library(asl::mapping ALIAS mapping)
target_include_directories(mapping PUBLIC include PRIVATE src)
target_compile_features(mapping PUBLIC cxx_std_20)
target_link_libraries(mapping PUBLIC asl::common Eigen3::Eigen PRIVATE PNG::PNG ZLIB::ZLIB)
asl_set_warnings(mapping)
