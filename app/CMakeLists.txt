# app/: the only Qt code. core/ (sessions and jobs, no widgets), gui/ (widgets), cli/ (asl).

# app/core: the Active SLAM session and map scoring (glue between sim, rl and mapping).
if(ASL_BUILD_RL)
  add_library(app_core STATIC
    core/map_scoring.cpp
    core/active_slam_session.cpp
  )
  add_library(asl::app_core ALIAS app_core)
  target_include_directories(app_core PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(app_core PUBLIC asl::sim asl::mapping asl::rl)
  asl_set_warnings(app_core)
endif()

# The asl command line tool. Each command is one cmd_*.cpp that registers itself.
add_executable(asl
  cli/main.cpp
  cli/cli.cpp
  cli/cmd_render.cpp
  cli/cmd_bench_render.cpp
  cli/cmd_slam_eval.cpp
  cli/cmd_bench_sim.cpp
)
target_include_directories(asl PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(asl PRIVATE asl::common asl::sim asl::mapping Threads::Threads)
if(ASL_BUILD_RL)
  target_sources(asl PRIVATE
    cli/exploration_flags.cpp
    cli/cmd_train.cpp
    cli/cmd_eval.cpp
    cli/cmd_explore.cpp
    cli/cmd_export_policy.cpp
  )
  target_link_libraries(asl PRIVATE asl::rl asl::app_core)
  target_compile_definitions(asl PRIVATE ASL_HAVE_RL=1 ASL_SLAM_EVAL_IN_ASL_SLAM=1)
  # asl slam-eval runs in asl-slam: the mapping commands without libtorch's ~160 MiB of
  # libraries (see cli/cmd_slam_eval.cpp)
  add_executable(asl-slam cli/main.cpp cli/cli.cpp cli/cmd_slam_eval.cpp)
  target_include_directories(asl-slam PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(asl-slam PRIVATE asl::common asl::mapping)
  asl_set_warnings(asl-slam)
  add_dependencies(asl asl-slam)
endif()
asl_set_warnings(asl)

add_subdirectory(gui)
if(TARGET asl::app_core)
  add_subdirectory(figures)  # asl-figures: the plots of docs/RESULTS.md
endif()
