# Simulator micro-benchmarks (Google Benchmark). The end-to-end figure is `asl bench sim`.
add_executable(sim_bench simulator_bench.cpp)
target_link_libraries(sim_bench PRIVATE asl::sim benchmark::benchmark)
asl_set_warnings(sim_bench)
