// A NaN in a loss stops the update, restores the weights and the Adam state from before it, bit
// for bit, reports it, and training goes on (DESIGN: a numerical blow-up is detected, counted,
// reported and recovered from, never a crash).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/atomic_file.h"
#include "rl/checkpoint.h"
#include "rl/synthetic_env.h"
#include "rl/trainer.h"

#include "agent.h"

namespace asl::rl {
namespace {

const NetworkInput kInput{.channels = 3, .height = 36, .width = 48, .state_size = 2};

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("asl_rl_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Name -> values of every tensor (net.* and adam.*).
using TensorMap = std::map<std::string, std::vector<float>>;

TensorMap ToMap(const std::vector<NamedTensor>& tensors) {
  TensorMap map;
  for (const NamedTensor& t : tensors) map[t.name] = t.values;
  return map;
}

// True when both hold the same names and bitwise-identical values (NaN-safe, -0 != +0).
bool BitwiseEqual(const TensorMap& a, const TensorMap& b) {
  if (a.size() != b.size()) return false;
  for (const auto& [name, values] : a) {
    const auto it = b.find(name);
    if (it == b.end() || it->second.size() != values.size()) return false;
    if (std::memcmp(values.data(), it->second.data(), values.size() * sizeof(float)) != 0) {
      return false;
    }
  }
  return true;
}

// A random rollout of `k` samples for kInput.
struct Rollout {
  std::vector<float> images, states, actions, log_probs, advantages, returns, values;

  internal::RolloutView View() const {
    return {.size = static_cast<int>(log_probs.size()),
            .images = images.data(),
            .states = states.data(),
            .actions = actions.data(),
            .log_probs = log_probs.data(),
            .advantages = advantages.data(),
            .returns = returns.data(),
            .values = values.data()};
  }
};

Rollout RandomRollout(int k, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::normal_distribution<float> n(0.0f, 1.0f);
  Rollout r;
  r.images.resize(static_cast<size_t>(k) * kInput.channels * kInput.height * kInput.width);
  for (float& x : r.images) x = u(rng);
  r.states.resize(static_cast<size_t>(k) * kInput.state_size);
  for (float& x : r.states) x = u(rng);
  r.actions.resize(static_cast<size_t>(k) * 2);
  for (float& x : r.actions) x = n(rng);
  for (int i = 0; i < k; ++i) {
    r.log_probs.push_back(-2.0f + 0.1f * n(rng));
    r.advantages.push_back(n(rng));
    r.returns.push_back(n(rng));
    r.values.push_back(n(rng));
  }
  return r;
}

PpoOptions SmallPpo() {
  PpoOptions ppo;
  ppo.minibatch_size = 8;
  ppo.num_minibatches = 40;
  ppo.sampling = MinibatchSampling::kWithReplacement;
  // without normalisation a NaN stays in its own sample: minibatches without it are clean, so
  // the update applies some steps before it meets the NaN, and those must be undone too
  ppo.normalize_advantages = false;
  return ppo;
}

NetworkOptions SmallNetwork() {
  NetworkOptions n;
  n.algo = Algo::kRppo;
  n.hidden_sizes = {32, 16};
  return n;
}

TEST(NanRecoveryTest, AgentUndoesTheStepsTakenBeforeTheBlowUp) {
  internal::Agent agent(SmallNetwork(), SmallPpo(), kInput, 3);
  const internal::UpdateSchedule schedule{.clip_epsilon = 0.2, .learning_rate = 1e-3};
  std::mt19937_64 rng(11);

  // a clean update changes the weights and reports nothing
  const Rollout clean = RandomRollout(64, 1);
  const TensorMap initial = ToMap(agent.ExportTensors(true));
  const internal::LearnerStats good = agent.Update(clean.View(), schedule, rng);
  EXPECT_FALSE(good.nan_restored);
  EXPECT_EQ(good.gradient_steps, 40);
  const TensorMap after_good = ToMap(agent.ExportTensors(true));
  EXPECT_FALSE(BitwiseEqual(initial, after_good));

  // one NaN return: the value loss of the first minibatch that draws it is NaN
  Rollout poisoned = RandomRollout(64, 2);
  poisoned.returns[17] = std::numeric_limits<float>::quiet_NaN();
  const internal::LearnerStats bad = agent.Update(poisoned.View(), schedule, rng);
  EXPECT_TRUE(bad.nan_restored);
  EXPECT_GT(bad.undone_steps, 0) << "the NaN came in the first minibatch: nothing was undone, "
                                    "so this seed does not test the restore";
  EXPECT_LT(bad.undone_steps, 40);
  EXPECT_EQ(bad.gradient_steps, 0);
  EXPECT_TRUE(std::isfinite(bad.policy_loss) && std::isfinite(bad.value_loss));
  EXPECT_TRUE(BitwiseEqual(ToMap(agent.ExportTensors(true)), after_good))
      << "the weights and Adam state must be those from before the bad update, bit for bit";

  // and the agent still learns
  const internal::LearnerStats next = agent.Update(clean.View(), schedule, rng);
  EXPECT_FALSE(next.nan_restored);
  EXPECT_EQ(next.gradient_steps, 40);
  EXPECT_FALSE(BitwiseEqual(ToMap(agent.ExportTensors(true)), after_good));
}

TEST(NanRecoveryTest, AnInfiniteGradientIsTreatedLikeANan) {
  internal::Agent agent(SmallNetwork(), SmallPpo(), kInput, 4);
  const internal::UpdateSchedule schedule{.clip_epsilon = 0.2, .learning_rate = 1e-3};
  std::mt19937_64 rng(12);
  Rollout poisoned = RandomRollout(64, 3);
  // every sample overflows: the first minibatch already fails, nothing is applied
  for (float& a : poisoned.advantages) a = std::numeric_limits<float>::infinity();
  const TensorMap before = ToMap(agent.ExportTensors(true));
  const internal::LearnerStats stats = agent.Update(poisoned.View(), schedule, rng);
  EXPECT_TRUE(stats.nan_restored);
  EXPECT_EQ(stats.undone_steps, 0);
  EXPECT_TRUE(BitwiseEqual(ToMap(agent.ExportTensors(true)), before));
}

// BrightTargetEnv whose reward is NaN at one step of env 0 (1-based over the env's lifetime).
class NanRewardEnv : public Env {
 public:
  NanRewardEnv(const BrightTargetOptions& options, int64_t nan_step)
      : inner_(options), nan_step_(nan_step) {}
  ObservationSpec observation_spec() const override { return inner_.observation_spec(); }
  void Reset(uint64_t seed, Observation& obs) override { inner_.Reset(seed, obs); }
  StepResult Step(const Action& action, Observation& obs) override {
    StepResult r = inner_.Step(action, obs);
    if (++steps_ == nan_step_) r.reward = std::numeric_limits<double>::quiet_NaN();
    return r;
  }

 private:
  BrightTargetEnv inner_;
  int64_t nan_step_ = 0;  // 0: never
  int64_t steps_ = 0;
};

TEST(NanRecoveryTest, TrainerReportsRestoresAndGoesOn) {
  const auto dir = TempDir("nan_recovery");
  TrainerOptions o;
  o.seed = 5;
  o.num_envs = 4;
  o.actor_threads = 2;
  o.learner_threads = 1;
  o.ppo.rollout_length = 32;
  o.ppo.minibatch_size = 16;
  o.ppo.num_minibatches = 16;
  o.ppo.normalize_advantages = false;
  o.network.hidden_sizes = {32, 16};
  o.total_steps = 4 * o.num_envs * o.ppo.rollout_length;  // 4 updates
  o.checkpoint_every_updates = 1;
  o.run_dir = dir.string();
  const BrightTargetOptions task{
      .channels = 3, .height = 36, .width = 48, .state_size = 2, .max_steps = 20};
  // env 0's 40th step falls in the rollout of update 2 (32 steps per env per update)
  const int64_t nan_step = 40;
  EnvFactory factory = [&](int n) {
    return std::make_unique<NanRewardEnv>(task, n == 0 ? nan_step : 0);
  };

  // The callback of update u runs before update u's checkpoint is written, so the file then
  // holds the state after update u − 1.
  std::vector<UpdateStats> updates;
  std::map<int64_t, TensorMap> state_after;  // update -> every tensor after it
  const auto checkpoint = dir / Trainer::kCheckpointFile;
  TrainerCallbacks callbacks;
  callbacks.on_update = [&](const UpdateStats& u) {
    updates.push_back(u);
    if (u.update >= 2) state_after[u.update - 1] = ToMap(LoadCheckpoint(checkpoint).tensors);
  };
  Trainer trainer(o, factory, callbacks);
  const RunSummary summary = trainer.Run();
  state_after[4] = ToMap(LoadCheckpoint(checkpoint).tensors);

  ASSERT_EQ(updates.size(), 4u);
  EXPECT_FALSE(updates[0].nan_restored);
  EXPECT_TRUE(updates[1].nan_restored) << "the NaN reward was in update 2's rollout";
  EXPECT_FALSE(updates[2].nan_restored);
  EXPECT_FALSE(updates[3].nan_restored);
  EXPECT_EQ(summary.nan_restored_updates, 1);
  EXPECT_EQ(summary.progress.updates, 4);

  // update 2 left the weights and the Adam state exactly as update 1 had left them
  ASSERT_EQ(state_after.size(), 4u);
  EXPECT_TRUE(BitwiseEqual(state_after[2], state_after[1]));
  // training went on: updates 3 and 4 changed them, with finite losses
  EXPECT_FALSE(BitwiseEqual(state_after[3], state_after[2]));
  EXPECT_FALSE(BitwiseEqual(state_after[4], state_after[3]));
  for (const UpdateStats& u : updates) {
    EXPECT_TRUE(std::isfinite(u.policy_loss) && std::isfinite(u.value_loss)) << u.update;
  }
  for (const auto& [name, values] : state_after[4]) {
    for (float v : values) ASSERT_TRUE(std::isfinite(v)) << name;
  }

  // updates.csv says which update was restored
  std::istringstream csv(ReadFile(dir / Trainer::kUpdatesFile));
  std::string header;
  std::getline(csv, header);
  std::vector<std::string> columns;
  for (std::istringstream h(header); std::getline(h, header, ',');) columns.push_back(header);
  const auto column = std::find(columns.begin(), columns.end(), "nan_restored") - columns.begin();
  ASSERT_LT(column, static_cast<long>(columns.size()));
  std::vector<std::string> flags;
  for (std::string line; std::getline(csv, line);) {
    std::istringstream fields(line);
    std::string field;
    for (long i = 0; i <= column; ++i) std::getline(fields, field, ',');
    flags.push_back(field);
  }
  EXPECT_EQ(flags, (std::vector<std::string>{"0", "1", "0", "0"}));
}

}  // namespace
}  // namespace asl::rl
