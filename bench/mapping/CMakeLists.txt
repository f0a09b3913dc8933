# SLAM micro-benchmarks (Google Benchmark). The end-to-end figures are `asl slam-eval`.
add_executable(mapping_bench mapping_bench.cpp)
target_include_directories(mapping_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/mapping)
target_link_libraries(mapping_bench PRIVATE asl::mapping benchmark::benchmark)
asl_set_warnings(mapping_bench)

# The scan matcher's basin of convergence on a real log (docs/BENCHMARKS.md, SLAM).
add_executable(match_basin match_basin.cpp)
target_link_libraries(match_basin PRIVATE asl::mapping)
asl_set_warnings(match_basin)
