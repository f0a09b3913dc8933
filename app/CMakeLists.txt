# app/: the only Qt code. core/ (sessions and jobs, no widgets), gui/ (widgets), cli/ (asl).

# The asl command line tool. Each command is one cmd_*.cpp that registers itself.
add_executable(asl
  cli/main.cpp
  cli/cli.cpp
  cli/cmd_slam_eval.cpp
  cli/cmd_bench_render.cpp
  cli/cmd_render.cpp
  cli/cmd_bench_sim.cpp
)
target_include_directories(asl PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(asl PRIVATE asl::common asl::sim asl::mapping Threads::Threads)
if(ASL_BUILD_RL)
  target_link_libraries(asl PRIVATE asl::rl)
  target_compile_definitions(asl PRIVATE ASL_HAVE_RL=1)
endif()
asl_set_warnings(asl)

add_subdirectory(gui)
