# rl tests. rl_test is torch-free (public API and rl/src/agent.h); rl_torch_test includes the
# private torch modules (network gradient check, PPO loss), so it is the one slow TU pair.
find_package(Torch REQUIRED)

asl_add_test(rl_test
  SOURCES
    ppo_math_test.cpp
    options_test.cpp
    checkpoint_test.cpp
    transfer_test.cpp
    trainer_test.cpp
  LIBS asl::rl)
target_include_directories(rl_test PRIVATE ${PROJECT_SOURCE_DIR}/rl/src)

asl_add_test(rl_torch_test
  SOURCES
    network_test.cpp
    ppo_loss_test.cpp
  LIBS asl::rl ${TORCH_LIBRARIES})
target_include_directories(rl_torch_test PRIVATE ${PROJECT_SOURCE_DIR}/rl/src)

# The exploration task: reward eq. (2), the spin detector, the env over the simulator, run.json,
# the ground an evaluated episode covered.
asl_add_test(exploration_test
  SOURCES
    exploration_reward_test.cpp
    exploration_env_test.cpp
    exploration_run_test.cpp
    ground_coverage_test.cpp
  LIBS asl::rl)

# Reliability: a NaN in a loss stops the update and restores the weights and Adam state; the
# trainer's fork-join worker pool (also run under ThreadSanitizer, scripts/sanitize.sh tsan).
asl_add_test(rl_reliability_test
  SOURCES nan_recovery_test.cpp worker_pool_test.cpp
  LIBS asl::rl)
target_include_directories(rl_reliability_test PRIVATE ${PROJECT_SOURCE_DIR}/rl/src)

# The D3QN baseline: dueling and double-DQN arithmetic, the replay buffer, a learning run on a
# discrete task, checkpoints, resume, and the Policy acting greedily in Q.
asl_add_test(d3qn_test
  SOURCES d3qn_test.cpp
  LIBS asl::rl ${TORCH_LIBRARIES})
target_include_directories(d3qn_test PRIVATE ${PROJECT_SOURCE_DIR}/rl/src)

# The policies shipped in assets/policies/ load and drive (the app opens with one).
asl_add_test(shipped_policy_test SOURCES shipped_policy_test.cpp LIBS asl::rl)
