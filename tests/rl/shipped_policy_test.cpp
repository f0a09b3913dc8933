// Every policy shipped in assets/policies/ loads, matches the environment it implies, and
// drives in complex.json (the world the shipped policy was fine-tuned in).
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "rl/evaluate.h"
#include "rl/exploration_env.h"
#include "rl/exploration_run.h"
#include "rl/policy.h"
#include "sim/robot_model.h"
#include "sim/world_io.h"

namespace asl::rl {
namespace {

std::vector<std::filesystem::path> ShippedPolicies() {
  std::vector<std::filesystem::path> found;
  std::error_code error;
  for (const auto& entry :
       std::filesystem::directory_iterator(sim::DefaultAssetsDir() / "policies", error)) {
    if (entry.path().extension() == ".ckpt") found.push_back(entry.path());
  }
  return found;
}

TEST(ShippedPolicyTest, EachShippedPolicyLoadsAndDrivesComplexWorld) {
  const std::vector<std::filesystem::path> policies = ShippedPolicies();
  ASSERT_FALSE(policies.empty()) << "no *.ckpt in " << sim::DefaultAssetsDir() / "policies"
                                 << ": the app opens with a shipped policy (docs/RESULTS.md)";
  const sim::WorldSpec world =
      sim::LoadWorld((sim::DefaultAssetsDir() / "worlds" / "complex.json").string());
  const sim::RobotModel robot = sim::LoadRobotModel(sim::DefaultTurtlebotUrdf());
  for (const std::filesystem::path& path : policies) {
    SCOPED_TRACE(path.string());
    std::unique_ptr<Policy> policy = Policy::Load(path);
    ExplorationEnvOptions options = EnvOptionsForPolicy(*policy, path);
    ExplorationEnv env(world, robot, options);
    ASSERT_TRUE(env.observation_spec() == policy->env_spec());
    EvaluationOptions evaluation;
    evaluation.episodes = 8;
    evaluation.seed = 1000;  // `asl eval`'s default episodes
    const EvaluationResult result = EvaluatePolicy(*policy, env, evaluation);
    // measured for the shipped policy (`asl eval --world assets/worlds/complex.json
    // --episodes 8`): 4 of 8 episodes run all 500 steps at 44 of the 50 a perfect one earns,
    // mean return 21.5; an untrained policy collides within ~50 steps (return about -8)
    int full_episodes = 0;
    for (const EvaluatedEpisode& e : result.episodes) {
      if (!e.collision && e.length == options.max_steps) ++full_episodes;
    }
    EXPECT_GE(full_episodes, 3);
    EXPECT_GT(result.mean_return, 12.0);
  }
}

}  // namespace
}  // namespace asl::rl
