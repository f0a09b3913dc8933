# Google Benchmark micro-benchmarks. End-to-end benchmarks are `asl bench ...` commands.
add_subdirectory(sim)
add_subdirectory(mapping)
if(ASL_BUILD_RL)
  add_subdirectory(rl)
endif()
