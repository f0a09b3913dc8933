# asl::rl: Qt-free. libtorch networks, the PPO/RPPO trainer, rollout collection over N envs,
# checkpoints and transfer. libtorch types never leave rl/src: only network.cpp and agent.cpp
# include torch (each such TU costs ~20 s and ~1 GB to compile), behind rl/src/agent.h.
find_package(Torch REQUIRED)

# Torch-free parts: options, PPO arithmetic, checkpoint files, the trainer loop, envs.
set(ASL_RL_SOURCES
  src/options.cpp
  src/ppo_math.cpp
  src/checkpoint.cpp
  src/worker_pool.cpp
  src/trainer.cpp
  src/d3qn_trainer.cpp
  src/replay_buffer.cpp
  src/training_common.cpp
  src/training_run.cpp
  src/policy.cpp
  src/evaluate.cpp
  src/ground_coverage.cpp
  src/synthetic_env.cpp
  src/runtime.cpp
)

# The paper's exploration task over the simulator (torch-free).
set(ASL_RL_EXPLORATION_SOURCES
  src/exploration_reward.cpp
  src/exploration_env.cpp
  src/exploration_run.cpp
)

# The TUs that include torch.
set(ASL_RL_TORCH_SOURCES
  src/network.cpp
  src/agent.cpp
  src/q_agent.cpp
)

add_library(rl STATIC ${ASL_RL_SOURCES} ${ASL_RL_EXPLORATION_SOURCES} ${ASL_RL_TORCH_SOURCES})
add_library(asl::rl ALIAS rl)
target_include_directories(rl PUBLIC include PRIVATE src)
target_compile_features(rl PUBLIC cxx_std_20)
# torch's headers warn under -Wpedantic/-Wshadow; keep our warnings on our own code only
target_include_directories(rl SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
target_link_libraries(rl
  PUBLIC asl::common asl::sim
  PRIVATE ${TORCH_LIBRARIES} Threads::Threads ZLIB::ZLIB)
asl_set_warnings(rl)
