# The fuzz corpus replayed in the normal build (CI): the same asl::fuzz functions as fuzz/.
set(ASL_REPLAY_SOURCES
  corpus_replay_test.cpp
  ${PROJECT_SOURCE_DIR}/fuzz/inputs_world.cpp
  ${PROJECT_SOURCE_DIR}/fuzz/inputs_urdf.cpp
  ${PROJECT_SOURCE_DIR}/fuzz/inputs_carmen.cpp
  ${PROJECT_SOURCE_DIR}/fuzz/inputs_pgm_yaml.cpp
)
set(ASL_REPLAY_LIBS asl::sim asl::mapping)
if(ASL_BUILD_RL)
  list(APPEND ASL_REPLAY_SOURCES ${PROJECT_SOURCE_DIR}/fuzz/inputs_checkpoint.cpp)
  list(APPEND ASL_REPLAY_LIBS asl::rl ZLIB::ZLIB)
endif()
asl_add_test(corpus_replay_test SOURCES ${ASL_REPLAY_SOURCES} LIBS ${ASL_REPLAY_LIBS})
target_include_directories(corpus_replay_test PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
if(ASL_BUILD_RL)
  target_compile_definitions(corpus_replay_test PRIVATE ASL_REPLAY_CHECKPOINTS)
endif()
