# Simulator micro-benchmarks (Google Benchmark). The end-to-end figure is `asl bench sim`.
add_executable(sim_bench simulator_bench.cpp)
target_link_libraries(sim_bench PRIVATE asl::sim benchmark::benchmark)
asl_set_warnings(sim_bench)

# Sensor micro-benchmarks. The end-to-end figure is `asl bench render`.
add_executable(render_bench render_benchmark.cpp)
target_link_libraries(render_bench PRIVATE asl::sim benchmark::benchmark)
asl_set_warnings(render_bench)

