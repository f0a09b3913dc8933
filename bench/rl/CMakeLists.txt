# End-to-end training throughput on the synthetic image task (no simulator needed).
add_executable(rl_train_throughput train_throughput.cpp)
target_link_libraries(rl_train_throughput PRIVATE asl::rl nlohmann_json::nlohmann_json)
target_include_directories(rl_train_throughput PRIVATE ${PROJECT_SOURCE_DIR}/rl/src)
asl_set_warnings(rl_train_throughput)

# Table 1 / Fig. 10: weights, FLOPs and single-observation inference time of rppo, conv, ppo.
add_executable(rl_inference_latency inference_latency.cpp)
target_link_libraries(rl_inference_latency PRIVATE asl::rl nlohmann_json::nlohmann_json)
target_include_directories(rl_inference_latency PRIVATE ${PROJECT_SOURCE_DIR}/rl/src)
asl_set_warnings(rl_inference_latency)
