# Tests of asl::mapping. The tests that read ../shared/datasets skip when it is absent.
asl_add_test(mapping_test
  SOURCES
    carmen_log_test.cpp
    frontier_test.cpp
    gmapping_test.cpp
    map_io_test.cpp
    metrics_test.cpp
    motion_model_test.cpp
    occupancy_grid_test.cpp
    resampling_test.cpp
    scan_matcher_test.cpp
    slam_eval_test.cpp
  LIBS asl::mapping ZLIB::ZLIB
  LABELS mapping
)
