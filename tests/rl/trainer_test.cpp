#include "rl/trainer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "rl/evaluate.h"
#include "rl/policy.h"
#include "rl/synthetic_env.h"

#include "shaped_env.h"

namespace asl::rl {
namespace {

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("asl_rl_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

BrightTargetOptions SmallTask() {
  return {.channels = 3, .height = 36, .width = 48, .state_size = 2, .max_steps = 20};
}

EnvFactory Factory(BrightTargetOptions task = SmallTask()) {
  return [task](int) { return std::make_unique<BrightTargetEnv>(task); };
}

/// `inner`, keeping every action it is given, one list per episode.
class RecordingEnv final : public Env {
 public:
  explicit RecordingEnv(std::unique_ptr<Env> inner) : inner_(std::move(inner)) {}
  ObservationSpec observation_spec() const override { return inner_->observation_spec(); }
  void Reset(uint64_t seed, Observation& obs) override {
    episodes.emplace_back();
    inner_->Reset(seed, obs);
  }
  StepResult Step(const Action& action, Observation& obs) override {
    episodes.back().push_back(action.continuous);
    return inner_->Step(action, obs);
  }
  std::vector<std::vector<std::array<float, 2>>> episodes;

 private:
  std::unique_ptr<Env> inner_;
};

// A small, fast configuration: 8 envs × 32 steps per update, 1 thread per role.
TrainerOptions SmallRun(int updates) {
  TrainerOptions o;
  o.seed = 5;
  o.num_envs = 8;
  o.actor_threads = 2;
  o.learner_threads = 1;
  o.ppo.rollout_length = 32;
  o.ppo.minibatch_size = 64;
  o.ppo.num_minibatches = 16;
  o.ppo.learning_rate = 1e-3;
  o.ppo.learning_rate_final = 1e-3;
  // each step's reward depends on that step's action only: a short horizon keeps the
  // advantages from being swamped by later steps' noise
  o.ppo.gamma = 0.5;
  o.ppo.gae_lambda = 0.9;
  o.network.hidden_sizes = {64, 64};
  o.total_steps = static_cast<int64_t>(updates) * o.num_envs * o.ppo.rollout_length;
  return o;
}

// Trains a one-update source run in TempDir(name) and returns its checkpoint, for fine-tuning.
std::filesystem::path TrainSource(const std::string& name) {
  TrainerOptions source = SmallRun(1);
  source.run_dir = TempDir(name).string();
  Trainer(source, Factory()).Run();
  return std::filesystem::path(source.run_dir) / Trainer::kCheckpointFile;
}

// The network's tensors in a checkpoint by name ("net.*"; not the optimiser's).
std::map<std::string, std::vector<float>> NetworkTensors(const std::filesystem::path& file) {
  std::map<std::string, std::vector<float>> values;
  for (const NamedTensor& t : LoadCheckpoint(file).tensors) {
    if (t.name.rfind("net.", 0) == 0) values[t.name] = t.values;
  }
  return values;
}

std::vector<std::string> Lines(const std::filesystem::path& path) {
  std::istringstream in(ReadFile(path));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(TrainerTest, LearnsTheBrightTargetTask) {
  // A policy that ignores the image earns at best 10 per 20-step episode (a = (1, 0)); steering
  // at the bar earns up to 20. The trained policy's mean action must pass 15, which needs the
  // image, and the training returns must rise.
  const auto dir = TempDir("learn");
  TrainerOptions o = SmallRun(30);
  o.run_dir = dir.string();
  std::vector<double> returns;
  std::vector<UpdateStats> updates;
  Trainer trainer(
      o, Factory(),
      {.on_episode = [&](const EpisodeStats& e) { returns.push_back(e.episode_return); },
       .on_update = [&](const UpdateStats& u) { updates.push_back(u); },
       .on_gradient_step = {}});
  const RunSummary summary = trainer.Run();
  ASSERT_EQ(summary.progress.updates, 30);
  ASSERT_GT(returns.size(), 100u);
  auto mean_of = [&](size_t begin, size_t end) {
    double sum = 0;
    for (size_t i = begin; i < end; ++i) sum += returns[i];
    return sum / double(end - begin);
  };
  const double first = mean_of(0, 40);
  const double last = mean_of(returns.size() - 40, returns.size());
  EXPECT_LT(first, 5.0);
  EXPECT_GT(last, first + 7.0);
  EXPECT_EQ(summary.nan_restored_updates, 0);
  for (const UpdateStats& u : updates) {
    EXPECT_TRUE(std::isfinite(u.policy_loss) && std::isfinite(u.value_loss));
  }
  EXPECT_LT(updates.back().clip_epsilon, updates.front().clip_epsilon);

  // evaluate the checkpoint with mean actions on fresh episodes
  const std::unique_ptr<Policy> policy = Policy::Load(dir / Trainer::kCheckpointFile);
  BrightTargetEnv env(SmallTask());
  Observation obs;
  obs.Resize(env.observation_spec());
  double steering_error = 0.0;
  int steps = 0;
  for (int episode = 0; episode < 5; ++episode) {
    env.Reset(1000 + episode, obs);
    policy->Reset();
    for (bool done = false; !done;) {
      const double target = env.target_x();
      const Action action = policy->Act(obs);
      steering_error += std::abs(std::clamp<double>(action.continuous[1], -1, 1) - target);
      ++steps;
      const StepResult r = env.Step(action, obs);
      done = r.terminated || r.truncated;
    }
  }
  EXPECT_LT(steering_error / steps, 0.25);
  const EvaluationResult eval =
      EvaluatePolicy(*policy, env, {.episodes = 20, .stochastic = false, .seed = 3});
  EXPECT_EQ(eval.episodes.size(), 20u);
  EXPECT_GT(eval.mean_return, 15.0) << "training returns " << first << " -> " << last;
  EXPECT_LE(eval.collision_rate, 0.05);
  // stochastic evaluation is reproducible for a seed and worse than the mean action here
  const EvaluationResult noisy1 =
      EvaluatePolicy(*policy, env, {.episodes = 5, .stochastic = true, .seed = 4});
  const EvaluationResult noisy2 =
      EvaluatePolicy(*policy, env, {.episodes = 5, .stochastic = true, .seed = 4});
  EXPECT_EQ(noisy1.mean_return, noisy2.mean_return);
  EXPECT_LT(noisy1.mean_return, eval.mean_return);

  // training shaping (StepInfo::shaping_reward) is not part of an evaluated return
  ShapedEnv shaped(std::make_unique<BrightTargetEnv>(SmallTask()));
  const EvaluationResult shaped_eval =
      EvaluatePolicy(*policy, shaped, {.episodes = 20, .stochastic = false, .seed = 3});
  ASSERT_EQ(shaped_eval.episodes.size(), eval.episodes.size());
  for (size_t i = 0; i < eval.episodes.size(); ++i) {
    EXPECT_NEAR(shaped_eval.episodes[i].episode_return, eval.episodes[i].episode_return, 1e-9);
  }

  // each episode's mean action and share of steps beyond the clip are those of the actions the
  // env was given, before its clip; sampled actions go beyond [-1, 1] now and then
  RecordingEnv recording(std::make_unique<BrightTargetEnv>(SmallTask()));
  const EvaluationResult recorded =
      EvaluatePolicy(*policy, recording, {.episodes = 5, .stochastic = true, .seed = 4});
  ASSERT_EQ(recording.episodes.size(), recorded.episodes.size());
  int beyond_steps = 0;
  for (size_t i = 0; i < recorded.episodes.size(); ++i) {
    const std::vector<std::array<float, 2>>& actions = recording.episodes[i];
    ASSERT_EQ(static_cast<int>(actions.size()), recorded.episodes[i].length);
    std::array<double, 2> sum{};
    int beyond = 0;
    for (const std::array<float, 2>& a : actions) {
      sum[0] += a[0];
      sum[1] += a[1];
      beyond += (std::abs(a[0]) > 1.0F || std::abs(a[1]) > 1.0F) ? 1 : 0;
    }
    const double n = static_cast<double>(actions.size());
    EXPECT_NEAR(recorded.episodes[i].mean_action[0], sum[0] / n, 1e-9);
    EXPECT_NEAR(recorded.episodes[i].mean_action[1], sum[1] / n, 1e-9);
    EXPECT_NEAR(recorded.episodes[i].beyond_clip_fraction, beyond / n, 1e-12);
    beyond_steps += beyond;
  }
  EXPECT_GT(beyond_steps, 0) << "no sampled action beyond the clip: the check above is vacuous";
}

TEST(TrainerTest, EpisodeReturnsLeaveOutTrainingShaping) {
  // the first update's rollout comes from the same initial weights and seed with or without
  // shaping, so its episodes are the same; their reported returns must be too
  const auto first_returns = [](bool shaped) {
    std::vector<double> returns;
    const EnvFactory factory = [shaped](int) -> std::unique_ptr<Env> {
      auto env = std::make_unique<BrightTargetEnv>(SmallTask());
      if (!shaped) return env;
      return std::make_unique<ShapedEnv>(std::move(env));
    };
    Trainer trainer(
        SmallRun(1), factory,
        {.on_episode = [&](const EpisodeStats& e) { returns.push_back(e.episode_return); },
         .on_update = {},
         .on_gradient_step = {}});
    trainer.Run();
    return returns;
  };
  const std::vector<double> plain = first_returns(false), shaped = first_returns(true);
  ASSERT_GE(plain.size(), 8u);
  ASSERT_EQ(shaped.size(), plain.size());
  for (size_t i = 0; i < plain.size(); ++i) EXPECT_NEAR(shaped[i], plain[i], 1e-9) << i;
}

TEST(TrainerTest, ReportsEveryGradientStepBeforeItsUpdate) {
  TrainerOptions o = SmallRun(3);
  std::vector<GradientStepStats> steps;
  std::vector<UpdateStats> updates;
  std::vector<size_t> steps_at_update;
  Trainer trainer(o, Factory(),
                  {.on_episode = {},
                   .on_update =
                       [&](const UpdateStats& u) {
                         updates.push_back(u);
                         steps_at_update.push_back(steps.size());
                       },
                   .on_gradient_step = [&](const GradientStepStats& g) { steps.push_back(g); }});
  trainer.Run();
  const int per_update = o.ppo.num_minibatches;
  ASSERT_EQ(updates.size(), 3u);
  ASSERT_EQ(steps.size(), 3u * per_update);
  for (size_t u = 0; u < updates.size(); ++u) {
    // all of an update's steps arrive before its on_update, numbered 1..n, and their losses
    // average to the update's
    EXPECT_EQ(steps_at_update[u], (u + 1) * per_update);
    double policy = 0.0, value = 0.0, entropy = 0.0;
    for (int i = 0; i < per_update; ++i) {
      const GradientStepStats& g = steps[u * per_update + i];
      EXPECT_EQ(g.update, updates[u].update);
      EXPECT_EQ(g.step, i + 1);
      EXPECT_EQ(g.steps_in_update, per_update);
      EXPECT_TRUE(std::isfinite(g.grad_norm) && g.grad_norm > 0.0);
      policy += g.policy_loss / per_update;
      value += g.value_loss / per_update;
      entropy += g.entropy / per_update;
    }
    EXPECT_NEAR(policy, updates[u].policy_loss, 1e-9);
    EXPECT_NEAR(value, updates[u].value_loss, 1e-9);
    EXPECT_NEAR(entropy, updates[u].entropy, 1e-9);
  }
}

TEST(TrainerTest, SameSeedSameRun) {
  auto run = [](uint64_t seed) {
    TrainerOptions o = SmallRun(2);
    o.seed = seed;
    std::vector<double> trace;
    Trainer trainer(
        o, Factory(),
        {.on_episode = [&](const EpisodeStats& e) { trace.push_back(e.episode_return); },
         .on_update =
             [&](const UpdateStats& u) {
               trace.push_back(u.policy_loss);
               trace.push_back(u.value_loss);
             },
         .on_gradient_step = {}});
    trainer.Run();
    return trace;
  };
  const std::vector<double> a = run(3), b = run(3), c = run(4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(TrainerTest, StopThenResumeContinuesTheCurveWithoutDuplicates) {
  const auto dir = TempDir("resume");
  TrainerOptions o = SmallRun(100);
  o.run_dir = dir.string();
  o.checkpoint_every_updates = 1;
  {
    Trainer* self = nullptr;
    Trainer trainer(o, Factory(),
                    {.on_episode = {},
                     .on_update =
                         [&](const UpdateStats& u) {
                           if (u.update == 2) self->RequestStop();
                         },
                     .on_gradient_step = {}});
    self = &trainer;
    const RunSummary summary = trainer.Run();
    EXPECT_TRUE(summary.stopped);
    EXPECT_EQ(summary.progress.updates, 2);
  }
  EXPECT_EQ(LoadCheckpoint(dir / Trainer::kCheckpointFile).progress.updates, 2);
  // a crashed run may have written rows after its last checkpoint: they must be dropped
  {
    std::ofstream updates(dir / Trainer::kUpdatesFile, std::ios::app);
    updates << "3,999,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n";
  }
  o.resume = true;
  o.total_steps = SmallRun(4).total_steps;
  Trainer resumed(o, Factory());
  EXPECT_TRUE(resumed.resumed());
  EXPECT_EQ(resumed.progress().updates, 2);
  const RunSummary summary = resumed.Run();
  EXPECT_FALSE(summary.stopped);
  EXPECT_EQ(summary.progress.updates, 4);

  const std::vector<std::string> updates = Lines(dir / Trainer::kUpdatesFile);
  ASSERT_EQ(updates.size(), 5u);  // header + updates 1..4
  for (int i = 1; i <= 4; ++i)
    EXPECT_EQ(updates[i].substr(0, updates[i].find(',')), std::to_string(i));
  const std::vector<std::string> episodes = Lines(dir / Trainer::kEpisodesFile);
  ASSERT_GT(episodes.size(), 2u);
  for (size_t i = 1; i < episodes.size(); ++i) {
    EXPECT_EQ(episodes[i].substr(0, episodes[i].find(',')), std::to_string(i - 1))
        << "episode rows must be numbered without gaps or duplicates";
  }
}

TEST(TrainerTest, KeepsTheCheckpointOfEveryNthUpdate) {
  const auto dir = TempDir("keep");
  TrainerOptions o = SmallRun(5);
  o.run_dir = dir.string();
  o.checkpoint_every_updates = 3;  // the kept updates need not be checkpoint updates
  o.keep_checkpoint_every_updates = 2;
  Trainer trainer(o, Factory());
  trainer.Run();
  for (int update = 1; update <= 5; ++update) {
    const auto kept = dir / ("checkpoint_u" + std::to_string(update) + ".ckpt");
    ASSERT_EQ(std::filesystem::exists(kept), update % 2 == 0) << kept;
    if (update % 2 != 0) continue;
    EXPECT_EQ(LoadCheckpoint(kept).progress.updates, update);
  }
  EXPECT_EQ(LoadCheckpoint(dir / Trainer::kCheckpointFile).progress.updates, 5);
  // a kept checkpoint is a usable policy, and not the final one
  Observation probe;
  probe.Resize(BrightTargetEnv(SmallTask()).observation_spec());
  for (size_t i = 0; i < probe.image.size(); ++i) probe.image[i] = float(i % 7) / 7.0f;
  const auto kept = Policy::Load(dir / "checkpoint_u4.ckpt");
  const auto last = Policy::Load(dir / Trainer::kCheckpointFile);
  EXPECT_NE(kept->Act(probe, nullptr).continuous, last->Act(probe, nullptr).continuous);
}

TEST(TrainerTest, StartAndStopOnAThreadWritesACheckpoint) {
  const auto dir = TempDir("start_stop");
  TrainerOptions o = SmallRun(1000);
  o.run_dir = dir.string();
  Trainer trainer(o, Factory());
  trainer.Start();
  trainer.Pause();
  EXPECT_TRUE(trainer.paused());
  trainer.Continue();
  const RunSummary summary = trainer.Stop();
  EXPECT_TRUE(summary.stopped);
  const Checkpoint c = LoadCheckpoint(dir / Trainer::kCheckpointFile);
  EXPECT_EQ(c.progress.updates, summary.progress.updates);
  EXPECT_LT(c.progress.updates, 1000);
}

TEST(TrainerTest, FineTuningCopiesWeightsAndFreezesTheTrunk) {
  const auto source_file = TrainSource("transfer_source");

  const auto target_dir = TempDir("transfer_target");
  TrainerOptions target = SmallRun(2);
  target.seed = 11;
  target.run_dir = target_dir.string();
  target.transfer.source_checkpoint = source_file.string();
  target.transfer.freeze_trunk_updates = 2;
  const BrightTargetOptions task{
      .channels = 3, .height = 36, .width = 48, .state_size = 2, .max_steps = 30};
  std::vector<bool> frozen;
  Trainer trainer(target, Factory(task),
                  {.on_episode = {},
                   .on_update = [&](const UpdateStats& u) { frozen.push_back(u.trunk_frozen); },
                   .on_gradient_step = {}});
  EXPECT_EQ(trainer.transfer_report().skipped, 0);
  EXPECT_GT(trainer.transfer_report().copied, 10);
  trainer.Run();
  EXPECT_EQ(frozen, (std::vector<bool>{true, true}));

  // a resumed fine-tuning still reports what its transfer copied when it started
  TrainerOptions resume = target;
  resume.resume = true;
  resume.total_steps = SmallRun(3).total_steps;
  Trainer resumed(resume, Factory(task));
  EXPECT_TRUE(resumed.resumed());
  EXPECT_EQ(resumed.transfer_report().copied, trainer.transfer_report().copied);
  EXPECT_EQ(resumed.transfer_report().skipped, 0);
  EXPECT_EQ(resumed.transfer_report().copied_names, trainer.transfer_report().copied_names);

  const auto before = NetworkTensors(source_file);
  const auto after = NetworkTensors(target_dir / Trainer::kCheckpointFile);
  EXPECT_EQ(after.at("net.conv1.weight"), before.at("net.conv1.weight"));
  EXPECT_EQ(after.at("net.conv3_pointwise.bias"), before.at("net.conv3_pointwise.bias"));
  EXPECT_NE(after.at("net.actor.0.weight"), before.at("net.actor.0.weight"));
}

// What the tests of a transfer's first stage read from each update: whether the trunk was
// frozen, the policy's KL and the learning rate.
struct UpdateLog {
  std::vector<bool> frozen;
  std::vector<double> kl, learning_rate;
  TrainerCallbacks Callbacks() {
    return {.on_episode = {},
            .on_update =
                [this](const UpdateStats& u) {
                  frozen.push_back(u.trunk_frozen);
                  kl.push_back(u.approx_kl);
                  learning_rate.push_back(u.learning_rate);
                },
            .on_gradient_step = {}};
  }
};

TEST(TrainerTest, CriticWarmupTrainsOnlyTheCriticThenEverything) {
  const auto source_file = TrainSource("critic_warmup_source");
  const auto is_critic = [](const std::string& name) { return name.rfind("net.critic.", 0) == 0; };

  const auto target_dir = TempDir("critic_warmup_target");
  TrainerOptions target = SmallRun(2);
  target.seed = 11;
  target.run_dir = target_dir.string();
  target.transfer.source_checkpoint = source_file.string();
  target.transfer.critic_warmup_updates = 2;
  target.ppo.learning_rate_warmup_updates = 2;
  UpdateLog per_update;
  Trainer(target, Factory(), per_update.Callbacks()).Run();
  const auto before = NetworkTensors(source_file);
  const auto warmed = NetworkTensors(target_dir / Trainer::kCheckpointFile);
  int critic_changed = 0;
  for (const auto& [name, values] : before) {
    if (is_critic(name)) {
      critic_changed += warmed.at(name) != values;
    } else {
      // bit for bit: the policy the warm-up collects with is the source's
      EXPECT_EQ(warmed.at(name), values) << name;
    }
  }
  EXPECT_GT(critic_changed, 0);
  EXPECT_EQ(per_update.frozen, (std::vector<bool>{true, true}));
  // the policy never moved, so every minibatch saw the rollout's own probabilities
  for (double k : per_update.kl) EXPECT_NEAR(k, 0.0, 1e-6);

  // the update after the warm-up trains the whole network
  TrainerOptions resume = target;
  resume.resume = true;
  resume.total_steps = SmallRun(3).total_steps;
  Trainer(resume, Factory(), per_update.Callbacks()).Run();
  const auto after = NetworkTensors(target_dir / Trainer::kCheckpointFile);
  EXPECT_NE(after.at("net.actor.0.weight"), warmed.at("net.actor.0.weight"));
  EXPECT_NE(after.at("net.conv1.weight"), warmed.at("net.conv1.weight"));
  EXPECT_NE(after.at("net.log_std"), warmed.at("net.log_std"));
  EXPECT_EQ(per_update.frozen, (std::vector<bool>{true, true, false}));
  EXPECT_GT(per_update.kl.back(), 0.0);
  // the learning-rate warm-up (2 updates) ran for the critic, and starts again for the policy,
  // whose Adam state is fresh at update 3 (the schedule's rate is constant: 1e-3)
  ASSERT_EQ(per_update.learning_rate.size(), 3u);
  EXPECT_NEAR(per_update.learning_rate[0], 0.5e-3, 1e-12);
  EXPECT_NEAR(per_update.learning_rate[1], 1e-3, 1e-12);
  EXPECT_NEAR(per_update.learning_rate[2], 0.5e-3, 1e-12);
}

TEST(TrainerTest, FreshOnlyTrainsTheFreshHeadAndTheCriticThenEverything) {
  const auto source_file = TrainSource("fresh_only_source");
  const auto trained_first = [](const std::string& name) {
    return name.rfind("net.critic.", 0) == 0 || name.rfind("net.actor.4.", 0) == 0;
  };

  const auto target_dir = TempDir("fresh_only_target");
  TrainerOptions target = SmallRun(1);
  target.seed = 11;
  target.run_dir = target_dir.string();
  target.transfer.source_checkpoint = source_file.string();
  target.transfer.fresh_tensors = {"net.actor.4"};
  target.transfer.fresh_only_updates = 2;
  target.ppo.learning_rate_warmup_updates = 2;
  UpdateLog per_update;
  const auto run_to = [&](int updates) {
    TrainerOptions o = target;
    o.resume = updates > 1;
    o.total_steps = SmallRun(updates).total_steps;
    Trainer(o, Factory(), per_update.Callbacks()).Run();
    return NetworkTensors(target_dir / Trainer::kCheckpointFile);
  };
  // the second fresh-only update is a resumed run's: the fresh tensors are named again then
  run_to(1);
  const auto probed = run_to(2);
  const auto before = NetworkTensors(source_file);
  int critic_changed = 0;
  for (const auto& [name, values] : before) {
    if (name.rfind("net.critic.", 0) == 0) critic_changed += probed.at(name) != values;
    // bit for bit: the trunk, the relational block and the copied actor layers as copied
    if (!trained_first(name)) {
      EXPECT_EQ(probed.at(name), values) << name;
    }
  }
  EXPECT_GT(critic_changed, 0);
  EXPECT_EQ(per_update.frozen, (std::vector<bool>{true, true}));
  // the policy moved in both updates, through its fresh output layer alone
  ASSERT_EQ(per_update.kl.size(), 2u);
  EXPECT_GT(per_update.kl[0], 0.0);
  EXPECT_GT(per_update.kl[1], 0.0);

  // the update after them trains the whole network, its learning rate warming up again
  const auto after = run_to(3);
  EXPECT_NE(after.at("net.actor.0.weight"), probed.at("net.actor.0.weight"));
  EXPECT_NE(after.at("net.conv1.weight"), probed.at("net.conv1.weight"));
  EXPECT_NE(after.at("net.log_std"), probed.at("net.log_std"));
  EXPECT_EQ(per_update.frozen, (std::vector<bool>{true, true, false}));
  ASSERT_EQ(per_update.learning_rate.size(), 3u);
  EXPECT_NEAR(per_update.learning_rate[0], 0.5e-3, 1e-12);
  EXPECT_NEAR(per_update.learning_rate[1], 1e-3, 1e-12);
  EXPECT_NEAR(per_update.learning_rate[2], 0.5e-3, 1e-12);
}

// The moving average's tensors in a checkpoint, by the name of the tensor they average.
std::map<std::string, std::vector<float>> AverageTensors(const std::filesystem::path& file) {
  std::map<std::string, std::vector<float>> values;
  for (const NamedTensor& t : LoadCheckpoint(file).tensors) {
    if (t.name.rfind(kAverageTensorPrefix, 0) == 0) {
      values[t.name.substr(kAverageTensorPrefix.size())] = t.values;
    }
  }
  return values;
}

// Checks θ̄_u = d·θ̄_(u−1) + (1 − d)·θ_u on the kept checkpoints of updates first..last of the
// run in `dir`, starting from `previous` (θ̄ before update `first`).
void ExpectAverageOfEachUpdate(const std::filesystem::path& dir, double d, int first, int last,
                               std::map<std::string, std::vector<float>> previous) {
  for (int update = first; update <= last; ++update) {
    const auto kept = dir / ("checkpoint_u" + std::to_string(update) + ".ckpt");
    const auto weights = NetworkTensors(kept);
    const auto average = AverageTensors(kept);
    ASSERT_EQ(average.size(), weights.size()) << kept;
    int lagging = 0;
    for (const auto& [name, values] : weights) {
      const std::vector<float>& got = average.at(name);
      ASSERT_EQ(got.size(), values.size()) << name;
      for (size_t i = 0; i < values.size(); ++i) {
        const double expected = d * previous.at(name)[i] + (1.0 - d) * values[i];
        ASSERT_NEAR(got[i], expected, 1e-6 * (1.0 + std::abs(expected)))
            << name << "[" << i << "] in " << kept;
      }
      lagging += got != values;
    }
    EXPECT_GT(lagging, 0) << "the average lags the weights in " << kept;
    previous = average;
  }
}

TEST(TrainerTest, TheMovingAverageFollowsEveryUpdateAndLeavesTheRunAsItIs) {
  const auto source_file = TrainSource("ema_source");
  const double d = 0.75;
  // a fine-tuning, so that the weights the average starts from are known: the source's
  const auto fine_tune = [&](const std::string& name, double decay) {
    TrainerOptions o = SmallRun(3);
    o.seed = 11;
    o.run_dir = TempDir(name).string();
    o.keep_checkpoint_every_updates = 1;
    o.transfer.source_checkpoint = source_file.string();
    o.ppo.ema_decay = decay;
    return o;
  };
  const TrainerOptions averaged = fine_tune("ema_on", d);
  Trainer(averaged, Factory()).Run();
  const std::filesystem::path dir = averaged.run_dir;
  ExpectAverageOfEachUpdate(dir, d, 1, 3, NetworkTensors(source_file));

  // training never reads it: without it the run's weights are the same, bit for bit
  const TrainerOptions plain = fine_tune("ema_off", 0.0);
  Trainer(plain, Factory()).Run();
  const auto plain_file = std::filesystem::path(plain.run_dir) / Trainer::kCheckpointFile;
  EXPECT_EQ(NetworkTensors(plain_file), NetworkTensors(dir / Trainer::kCheckpointFile));
  EXPECT_TRUE(AverageTensors(plain_file).empty());

  // a resumed run goes on from the average it saved, not from its weights
  TrainerOptions split = fine_tune("ema_resumed", d);
  split.total_steps = SmallRun(1).total_steps;
  Trainer(split, Factory()).Run();
  split.resume = true;
  split.total_steps = SmallRun(3).total_steps;
  Trainer(split, Factory()).Run();
  const std::filesystem::path split_dir = split.run_dir;
  ExpectAverageOfEachUpdate(split_dir, d, 2, 3, AverageTensors(split_dir / "checkpoint_u1.ckpt"));

  // a policy acts with either; a file without an average says so
  Observation probe;
  probe.Resize(BrightTargetEnv(SmallTask()).observation_spec());
  for (size_t i = 0; i < probe.image.size(); ++i) probe.image[i] = float(i % 5) / 5.0f;
  const auto trained = Policy::Load(dir / Trainer::kCheckpointFile);
  const auto average = Policy::Load(dir / Trainer::kCheckpointFile, PolicyWeights::kAverage);
  EXPECT_NE(trained->Act(probe, nullptr).continuous, average->Act(probe, nullptr).continuous);
  EXPECT_TRUE(trained->has_average());
  EXPECT_TRUE(average->has_average());
  EXPECT_FALSE(Policy::Load(plain_file)->has_average());
  try {
    Policy::Load(plain_file, PolicyWeights::kAverage);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("keeps no moving average"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("--ema-decay"));
  }
}

TEST(TrainerTest, SourceWeightBlendsTheCopiedNetworkWithTheRunsOwnInitialisation) {
  // two fine-tunings of one source that differ only in transfer.source_weight, the trunk frozen
  // all along: each run's conv1 is w * source + (1 - w) * fresh, with the same fresh weights
  // (the run's seed), so both give back one and the same fresh tensor
  const auto source_file = TrainSource("blend_source");
  const auto conv1_of = [](const std::filesystem::path& file) {
    return NetworkTensors(file).at("net.conv1.weight");
  };
  const std::vector<float> s = conv1_of(source_file);
  const auto fine_tune = [&](double weight, const std::string& name) {
    const auto dir = TempDir(name);
    TrainerOptions target = SmallRun(2);
    target.seed = 11;
    target.run_dir = dir.string();
    target.transfer.source_checkpoint = source_file.string();
    target.transfer.freeze_trunk_updates = 2;
    target.transfer.source_weight = weight;
    Trainer(target, Factory()).Run();
    return conv1_of(dir / Trainer::kCheckpointFile);
  };
  const std::vector<float> half = fine_tune(0.5, "blend_half");
  const std::vector<float> quarter = fine_tune(0.25, "blend_quarter");
  ASSERT_EQ(s.size(), half.size());
  ASSERT_EQ(s.size(), quarter.size());
  double largest_difference = 0.0;
  for (size_t k = 0; k < s.size(); ++k) {
    const double fresh_from_half = (half[k] - 0.5 * s[k]) / 0.5;
    const double fresh_from_quarter = (quarter[k] - 0.25 * s[k]) / 0.75;
    ASSERT_NEAR(fresh_from_half, fresh_from_quarter, 1e-5 * (1.0 + std::abs(fresh_from_half)))
        << "conv1.weight[" << k << "]";
    largest_difference = std::max(largest_difference, std::abs(fresh_from_half - s[k]));
  }
  // the fresh weights are not the source's, so the blends really moved
  EXPECT_GT(largest_difference, 1e-3);
}

}  // namespace
}  // namespace asl::rl

namespace asl::rl {
namespace {

// The warm-up scales the step size the optimiser takes, not only the reported one. The first
// step of a reset Adam moves each weight by lr·g/(|g| + ε): with one gradient step per update and
// the same seed (the same rollout, so the same g), the first update of a fine-tuning with a
// 10-update warm-up moves the copied weights exactly a tenth as far as one without.
TEST(TrainerTest, LearningRateWarmupScalesTheFirstUpdatesAndAResumeContinuesIt) {
  const auto source_file = TrainSource("warmup_source");
  const auto copied = NetworkTensors(source_file);

  // mean |Δw| of the trunk and actor weights after one fine-tuning update
  auto first_update_change = [&](int warmup_updates, std::vector<double>& rates) {
    const auto dir = TempDir("warmup_" + std::to_string(warmup_updates));
    TrainerOptions o = SmallRun(1);
    o.seed = 11;
    o.run_dir = dir.string();
    o.transfer.source_checkpoint = source_file.string();
    o.ppo.learning_rate_warmup_updates = warmup_updates;
    o.ppo.num_minibatches = 1;
    o.ppo.epochs = 1;
    o.actor_threads = 1;
    Trainer(o, Factory(),
            {.on_episode = {},
             .on_update = [&](const UpdateStats& u) { rates.push_back(u.learning_rate); },
             .on_gradient_step = {}})
        .Run();
    double sum = 0.0;
    int64_t count = 0;
    for (const NamedTensor& t : LoadCheckpoint(dir / Trainer::kCheckpointFile).tensors) {
      // the network's weights ("net.…"), not the optimiser's moments ("adam.m.net.…")
      if (!t.name.starts_with("net.") || t.name.find("weight") == std::string::npos) continue;
      const std::vector<float>& before = copied.at(t.name);
      for (size_t i = 0; i < t.values.size(); ++i) sum += std::abs(t.values[i] - before[i]);
      count += static_cast<int64_t>(t.values.size());
    }
    return sum / double(count);
  };
  std::vector<double> full_rates, warm_rates;
  const double full = first_update_change(0, full_rates);
  const double warm = first_update_change(10, warm_rates);
  ASSERT_EQ(full_rates.size(), 1u);
  ASSERT_EQ(warm_rates.size(), 1u);
  EXPECT_DOUBLE_EQ(full_rates[0], 1e-3);
  EXPECT_DOUBLE_EQ(warm_rates[0], 1e-4);
  EXPECT_GT(full, 0.0);
  EXPECT_NEAR(warm / full, 0.1, 1e-3) << "full " << full << ", warm-up " << warm;

  // a resumed run continues the ramp from its update count: 1/4, 2/4 | 3/4, 1, 1
  const auto dir = TempDir("warmup_resume");
  TrainerOptions o = SmallRun(2);
  o.run_dir = dir.string();
  o.ppo.learning_rate_warmup_updates = 4;
  std::vector<double> rates;
  const TrainerCallbacks record{
      .on_episode = {},
      .on_update = [&](const UpdateStats& u) { rates.push_back(u.learning_rate); },
      .on_gradient_step = {}};
  Trainer(o, Factory(), record).Run();
  o.resume = true;
  o.total_steps = SmallRun(5).total_steps;
  Trainer(o, Factory(), record).Run();
  ASSERT_EQ(rates.size(), 5u);
  const std::vector<double> expected = {2.5e-4, 5e-4, 7.5e-4, 1e-3, 1e-3};
  for (size_t i = 0; i < rates.size(); ++i)
    EXPECT_DOUBLE_EQ(rates[i], expected[i]) << "update " << i + 1;
}

TEST(TrainerTest, StopDuringCollectionDropsThePartialRollout) {
  const auto dir = TempDir("stop_mid");
  TrainerOptions o = SmallRun(10);
  o.run_dir = dir.string();
  o.ppo.rollout_length = 64;  // longer than one 20-step episode
  Trainer* self = nullptr;
  int episodes_seen = 0;
  Trainer trainer(o, Factory(),
                  {.on_episode =
                       [&](const EpisodeStats&) {
                         if (++episodes_seen == 1) self->RequestStop();
                       },
                   .on_update = {},
                   .on_gradient_step = {}});
  self = &trainer;
  const RunSummary summary = trainer.Run();
  EXPECT_TRUE(summary.stopped);
  EXPECT_EQ(summary.progress.updates, 0);
  EXPECT_EQ(summary.progress.env_steps, 0);
  EXPECT_EQ(summary.progress.episodes, 0);
  EXPECT_GE(episodes_seen, 1);
  EXPECT_EQ(LoadCheckpoint(dir / Trainer::kCheckpointFile).progress.env_steps, 0);
}

TEST(TrainerTest, FrameStackAndStateOptionsShapeTheNetworkAndThePolicy) {
  const auto dir = TempDir("frame_stack");
  TrainerOptions o = SmallRun(1);
  o.run_dir = dir.string();
  o.observation.frame_stack = 3;
  o.observation.use_state = false;
  Trainer trainer(o, Factory());
  EXPECT_EQ(trainer.network_input(),
            (NetworkInput{.channels = 9, .height = 36, .width = 48, .state_size = 0}));
  trainer.Run();
  const std::unique_ptr<Policy> policy = Policy::Load(dir / Trainer::kCheckpointFile);
  EXPECT_EQ(policy->env_spec(),
            (ObservationSpec{.channels = 3, .height = 36, .width = 48, .state_size = 0}));
  BrightTargetEnv env(SmallTask());
  Observation obs;
  obs.Resize(env.observation_spec());
  env.Reset(1, obs);
  policy->Reset();
  const Action first = policy->Act(obs);
  EXPECT_TRUE(std::isfinite(first.continuous[0]) && std::isfinite(first.continuous[1]));
  // a frame of the wrong size is an input error naming the sizes
  Observation wrong;
  wrong.Resize({.channels = 3, .height = 60, .width = 80, .state_size = 0});
  EXPECT_THROW(policy->Act(wrong), InputError);
}

}  // namespace
}  // namespace asl::rl
