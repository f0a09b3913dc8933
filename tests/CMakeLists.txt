# One folder of tests per library: tests/<lib>/<unit>_test.cpp.
add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(mapping)
add_subdirectory(fuzz)  # replays tests/fuzz_corpus through the readers (no clang needed)
if(ASL_BUILD_RL)
  add_subdirectory(rl)
endif()
if(ASL_BUILD_APP)
  add_subdirectory(app)
  add_subdirectory(cli)  # runs the asl binary on bad input
endif()
