# End-to-end training throughput on the synthetic image task (no simulator needed).
add_executable(rl_train_throughput train_throughput.cpp)
target_link_libraries(rl_train_throughput PRIVATE asl::rl nlohmann_json::nlohmann_json)
target_include_directories(rl_train_throughput PRIVATE ${PROJECT_SOURCE_DIR}/rl/src)
asl_set_warnings(rl_train_throughput)
