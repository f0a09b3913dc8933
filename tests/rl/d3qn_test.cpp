#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "rl/d3qn_trainer.h"
#include "rl/evaluate.h"
#include "rl/policy.h"
#include "rl/synthetic_env.h"
#include "rl/training_run.h"

#include "agent.h"
#include "network_modules.h"
#include "q_agent.h"
#include "replay_buffer.h"
#include "shaped_env.h"

namespace asl::rl {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("asl_d3qn_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

torch::Tensor Tensor2(std::vector<float> values, int64_t rows, int64_t cols) {
  return torch::from_blob(values.data(), {rows, cols}, torch::kFloat).clone();
}
torch::Tensor Tensor1(std::vector<float> values) {
  return torch::from_blob(values.data(), {static_cast<int64_t>(values.size())}, torch::kFloat)
      .clone();
}
std::vector<float> Values(const torch::Tensor& t) {
  const torch::Tensor c = t.contiguous();
  return {c.data_ptr<float>(), c.data_ptr<float>() + c.numel()};
}

// ---- the dueling combination, the (double) DQN target and the Huber loss, by hand ----

TEST(D3qnMathTest, DuelingCombinationSubtractsTheMeanAdvantage) {
  // Q = V + A − mean_a A: row 0 mean A = 2, row 1 mean A = 1
  const torch::Tensor q =
      internal::CombineDueling(Tensor1({1.0f, -2.0f}), Tensor2({1, 2, 3, 0, 0, 3}, 2, 3));
  EXPECT_THAT(Values(q), ::testing::Pointwise(::testing::FloatNear(1e-6f),
                                              std::vector<float>{0, 1, 2, -3, -3, 0}));
  // a (B, 1) value gives the same
  const torch::Tensor q2 =
      internal::CombineDueling(Tensor2({1.0f, -2.0f}, 2, 1), Tensor2({1, 2, 3, 0, 0, 3}, 2, 3));
  EXPECT_TRUE(torch::equal(q, q2));
}

TEST(D3qnMathTest, DoubleDqnTargetTakesTheOnlineArgmaxValuedByTheTarget) {
  const torch::Tensor rewards = Tensor1({1.0f, 0.5f, -10.0f});
  const torch::Tensor terminal = Tensor1({0.0f, 0.0f, 1.0f});
  // online argmax: 1, 0, 0; target values there: 20, 7, 5 (the last is terminal)
  const torch::Tensor online = Tensor2({1, 5, 2, 3, 1, 0, 9, 0, 0}, 3, 3);
  const torch::Tensor target = Tensor2({10, 20, 30, 7, 8, 9, 5, 5, 5}, 3, 3);
  const torch::Tensor y = internal::DqnTargets(rewards, terminal, online, target, 0.9, true);
  EXPECT_THAT(Values(y), ::testing::Pointwise(::testing::FloatNear(1e-5f),
                                              std::vector<float>{19.0f, 6.8f, -10.0f}));
  // plain DQN: max of the target, 30 and 9
  const torch::Tensor y_max = internal::DqnTargets(rewards, terminal, online, target, 0.9, false);
  EXPECT_THAT(Values(y_max), ::testing::Pointwise(::testing::FloatNear(1e-5f),
                                                  std::vector<float>{28.0f, 8.6f, -10.0f}));
  EXPECT_FALSE(y.requires_grad());
}

TEST(D3qnMathTest, HuberLossIsQuadraticInsideDeltaAndLinearOutside) {
  // δ = 1: 0.5·0.25 = 0.125; |−2| − 0.5 = 1.5; 3 − 0.5 = 2.5 -> mean 1.375
  EXPECT_NEAR(internal::HuberLoss(Tensor1({0.5f, -2.0f, 3.0f}), 1.0).item<double>(), 1.375, 1e-6);
  // δ = 2: 0.125, 0.5·4 = 2, 2·(3 − 1) = 4 -> mean 6.125 / 3
  EXPECT_NEAR(internal::HuberLoss(Tensor1({0.5f, -2.0f, 3.0f}), 2.0).item<double>(), 6.125 / 3,
              1e-6);
}

const NetworkInput kInput{.channels = 3, .height = 36, .width = 48, .state_size = 2};

NetworkOptions SmallQNetwork(int actions) {
  NetworkOptions n;
  n.algo = Algo::kD3qn;
  n.hidden_sizes = {32, 16};
  n.num_actions = actions;
  return n;
}

TEST(DuelingQTest, OutputsOneQPerActionWhoseMeanIsTheValueStream) {
  internal::DuelingQ net(SmallQNetwork(5), kInput);
  std::mt19937_64 rng(3);
  net->Initialize(rng);
  torch::manual_seed(0);
  const torch::Tensor images = torch::rand({4, 3, 36, 48});
  const torch::Tensor states = torch::rand({4, 2});
  const torch::Tensor q = net->forward(images, states);
  ASSERT_EQ(q.sizes(), (std::vector<int64_t>{4, 5}));
  // mean_a Q(s, a) = V(s) by construction of the dueling head
  const torch::Tensor features = torch::cat({net->TrunkForward(images).flatten(1), states}, 1);
  const torch::Tensor value = net->value->forward(features).squeeze(1);
  EXPECT_TRUE(torch::allclose(q.mean(1), value, 1e-5, 1e-5));
  // the trunk is the ppo trunk, registered under the same names
  const NetworkSummary summary = net->Describe();
  EXPECT_EQ(summary.layers.front().name, "conv1");
  EXPECT_EQ(summary.layers[2].name, "conv3_depthwise");
  EXPECT_EQ(summary.layers.back().name, "advantage.4");
  EXPECT_EQ(summary.layers.back().output, "5");
}

TEST(DuelingQTest, ActorCriticRefusesTheD3qnAlgo) {
  EXPECT_THAT([] { internal::ActorCritic net(SmallQNetwork(5), kInput); },
              ThrowsMessage<InputError>(HasSubstr("d3qn is a Q network")));
}

// ---- the replay buffer ----

// An 8-bit value as the exploration env writes it (byte · 1/255).
float Byte(int64_t value) { return float(value) * (1.0f / 255.0f); }

// frame f of a stream: every pixel Byte(f % 250 + 1), state = (f, env)
std::vector<float> Frame(int frame_size, int64_t f) {
  return std::vector<float>(static_cast<size_t>(frame_size), Byte(f % 250 + 1));
}

TEST(ReplayBufferTest, ReturnsExactlyWhatWasAddedAcrossEpisodesAndWrapAround) {
  const int frame_size = 6, k = 3, envs = 2;
  internal::ReplayBuffer replay(
      {.envs = envs, .frame_size = frame_size, .frame_stack = k, .state_size = 2, .capacity = 40});
  // every env: episodes of 7 steps, the last one terminal on odd episodes (else truncated);
  // frame ids count up over the stream, so s' of a last step is the episode's final frame and
  // the next episode's first frame is a new id
  struct Truth {
    int64_t episode_start;  // frame id of the episode's first frame
    int action;
    float reward;
    bool terminal;
    bool has_next;
  };
  std::vector<std::map<int64_t, Truth>> truth(envs);
  std::vector<int64_t> next_id(envs, 0);
  for (int episode = 0; episode < 9; ++episode) {
    for (int n = 0; n < envs; ++n) {
      const int64_t start = next_id[n]++;
      const float state0[2] = {float(start), float(n)};
      replay.BeginEpisode(n, Frame(frame_size, start).data(), state0);
      int64_t current = start;
      for (int t = 0; t < 7; ++t) {
        const int64_t id = next_id[n]++;
        const bool last = t == 6;
        const bool terminal = last && episode % 2 == 1;
        const int action = static_cast<int>((current * 7 + n) % 5);
        const float reward = float(current) * 0.5f - n;
        const float state[2] = {float(id), float(n)};
        replay.AddStep(n, action, reward, terminal, Frame(frame_size, id).data(), state);
        truth[n][current] = {start, action, reward, terminal, true};
        truth[n][id] = {start, 0, 0.0f, false, false};
        current = id;
      }
    }
  }
  // 9 episodes × 7 steps per env added; the ring of 21 frames per env keeps the newest
  EXPECT_EQ(replay.added(), 9 * 7 * envs);
  EXPECT_EQ(replay.frames_per_env(), 21);
  EXPECT_LE(replay.size(), 40);
  EXPECT_GE(replay.size(), 30);

  std::mt19937_64 rng(11);
  internal::ReplayBatch batch;
  replay.Sample(500, rng, batch);
  std::set<std::pair<int, int64_t>> seen;
  bool saw_terminal = false, saw_final_transition_truncated = false;
  for (int row = 0; row < 500; ++row) {
    const int n = static_cast<int>(batch.states[row * 2 + 1]);
    const int64_t id = static_cast<int64_t>(batch.states[row * 2]);
    ASSERT_TRUE(n == 0 || n == 1);
    ASSERT_TRUE(truth[n].count(id)) << "frame " << id;
    const Truth& t = truth[n].at(id);
    // only frames a transition leaves, and only the newest 21 frames of the env
    ASSERT_TRUE(t.has_next) << "the final frame " << id << " was sampled as s";
    ASSERT_GE(id, next_id[n] - 21);
    EXPECT_EQ(batch.actions[row], t.action);
    EXPECT_FLOAT_EQ(batch.rewards[row], t.reward);
    EXPECT_FLOAT_EQ(batch.terminal[row], t.terminal ? 1.0f : 0.0f);
    // s' is the next frame of the same stream (the final frame after a last step)
    EXPECT_EQ(static_cast<int64_t>(batch.next_states[row * 2]), id + 1);
    EXPECT_EQ(static_cast<int>(batch.next_states[row * 2 + 1]), n);
    EXPECT_FALSE(truth[n].at(id + 1).has_next && t.terminal);
    // the stacks: frames id−2..id (id−1..id+1 for s'), the episode's first frame repeated before it
    for (int i = 0; i < k; ++i) {
      const int64_t expected = std::max(id - (k - 1) + i, t.episode_start);
      const int64_t expected_next = std::max(id + 1 - (k - 1) + i, t.episode_start);
      for (int j = 0; j < frame_size; ++j) {
        ASSERT_EQ(batch.images[(row * k + i) * frame_size + j], Byte(expected % 250 + 1));
        ASSERT_EQ(batch.next_images[(row * k + i) * frame_size + j], Byte(expected_next % 250 + 1));
      }
    }
    seen.insert({n, id});
    saw_terminal = saw_terminal || t.terminal;
    saw_final_transition_truncated =
        saw_final_transition_truncated || (!t.terminal && !truth[n].at(id + 1).has_next);
  }
  EXPECT_TRUE(saw_terminal);
  EXPECT_TRUE(saw_final_transition_truncated);  // a truncated last step: not terminal
  EXPECT_GT(seen.size(), 25u);                  // spread over the whole window
}

TEST(ReplayBufferTest, QuantisesImagesToBytesExactlyForEightBitValues) {
  internal::ReplayBuffer replay(
      {.envs = 1, .frame_size = 256, .frame_stack = 1, .state_size = 0, .capacity = 4});
  std::vector<float> frame(256), next(256);
  for (int i = 0; i < 256; ++i) {
    frame[i] = Byte(i);
    next[i] = Byte(255 - i);
  }
  replay.BeginEpisode(0, frame.data(), nullptr);
  replay.AddStep(0, 2, 1.5f, true, next.data(), nullptr);
  std::mt19937_64 rng(1);
  internal::ReplayBatch batch;
  replay.Sample(1, rng, batch);
  EXPECT_EQ(batch.images, frame);
  EXPECT_EQ(batch.next_images, next);
  EXPECT_EQ(batch.actions[0], 2);
  EXPECT_FLOAT_EQ(batch.terminal[0], 1.0f);
}

// ---- learning ----

// A discrete bandit-like task: a bright bar at one of `positions` places; the action with the
// bar's index earns 1, any other ends the episode (terminal, 0). Episodes are truncated after
// max_steps. Optimal return: max_steps; a policy ignoring the image: ~1/(positions − 1)·...
class BarChoiceEnv : public Env {
 public:
  static constexpr int kPositions = 3;
  static constexpr int kMaxSteps = 10;

  ObservationSpec observation_spec() const override {
    return {.channels = 3, .height = 36, .width = 48, .state_size = 2};
  }
  int num_discrete_actions() const override { return kPositions; }
  void Reset(uint64_t seed, Observation& obs) override {
    rng_.seed(seed);
    steps_ = 0;
    Draw(obs);
  }
  StepResult Step(const Action& action, Observation& obs) override {
    StepResult result;
    ++steps_;
    if (action.discrete == target_) {
      result.reward = 1.0;
      result.truncated = steps_ >= kMaxSteps;
    } else {
      result.collision = true;
      result.terminated = true;
    }
    result.info.v_mps = 0.3;
    Draw(obs);
    return result;
  }

 private:
  void Draw(Observation& obs) {
    target_ = std::uniform_int_distribution<int>(0, kPositions - 1)(rng_);
    std::uniform_real_distribution<float> noise(0.0f, 0.1f);
    const int w = 48, h = 36, band = w / kPositions;
    for (int c = 0; c < 3; ++c) {
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          const bool bar = x / band == target_;
          obs.image[(c * h + y) * w + x] = bar ? 1.0f - noise(rng_) : noise(rng_);
        }
      }
    }
    obs.state[0] = float(steps_) / kMaxSteps;
    obs.state[1] = 0.0f;
  }
  std::mt19937_64 rng_;
  int target_ = 0;
  int steps_ = 0;
};

TrainerOptions SmallD3qnRun(int64_t steps) {
  TrainerOptions o;
  o.seed = 7;
  o.total_steps = steps;
  o.num_envs = 4;
  o.actor_threads = 2;
  o.learner_threads = 1;
  o.network = SmallQNetwork(BarChoiceEnv::kPositions);
  o.network.hidden_sizes = {64};
  o.d3qn.replay_capacity = 4000;
  o.d3qn.warmup_steps = 500;
  o.d3qn.train_every_steps = 4;
  o.d3qn.batch_size = 32;
  o.d3qn.steps_per_update = 400;
  o.d3qn.learning_rate = 1e-3;
  o.d3qn.learning_rate_final = 1e-3;
  o.d3qn.gamma = 0.5;
  o.d3qn.target_update_every_steps = 200;
  o.d3qn.epsilon_decay_fraction = 0.5;
  return o;
}

EnvFactory BarFactory() {
  return [](int) { return std::make_unique<BarChoiceEnv>(); };
}

TEST(D3qnTrainerTest, EpisodeReturnsLeaveOutTrainingShaping) {
  // 400 steps stay inside the 500-step warm-up: no learning, so the episodes are the same with
  // or without a shaping of 0.75 per step, and so must their reported returns be
  const auto returns_of = [](EnvFactory factory) {
    std::vector<double> returns;
    D3qnTrainer trainer(
        SmallD3qnRun(400), std::move(factory),
        {.on_episode = [&](const EpisodeStats& e) { returns.push_back(e.episode_return); },
         .on_update = {},
         .on_gradient_step = {}});
    trainer.Run();
    return returns;
  };
  const std::vector<double> plain = returns_of(BarFactory());
  const std::vector<double> shaped =
      returns_of([](int) { return std::make_unique<ShapedEnv>(std::make_unique<BarChoiceEnv>()); });
  ASSERT_GE(plain.size(), 20u);
  ASSERT_EQ(shaped.size(), plain.size());
  for (size_t i = 0; i < plain.size(); ++i) EXPECT_NEAR(shaped[i], plain[i], 1e-9) << i;
}

TEST(D3qnTrainerTest, LearnsTheBarChoiceTaskAndThePolicyActsGreedily) {
  // Choosing at random survives a step with p = 1/3: a return of about 0.5 per episode. The
  // greedy policy loaded from the checkpoint must read the bar from the image and average at
  // least 8 of the 10 possible.
  const auto dir = TempDir("learn");
  TrainerOptions o = SmallD3qnRun(3200);
  o.run_dir = dir.string();
  std::vector<D3qnUpdateStats> records;
  std::vector<UpdateStats> generic;
  std::vector<double> returns;
  D3qnTrainer trainer(
      o, BarFactory(),
      {.on_episode = [&](const EpisodeStats& e) { returns.push_back(e.episode_return); },
       .on_update = [&](const UpdateStats& u) { generic.push_back(u); },
       .on_gradient_step = {}},
      [&](const D3qnUpdateStats& u) { records.push_back(u); });
  const RunSummary summary = trainer.Run();
  EXPECT_EQ(summary.progress.env_steps, 3200);
  ASSERT_EQ(records.size(), 8u);
  ASSERT_EQ(generic.size(), records.size());
  // ε decays linearly to its final value at half the run; learning starts after the warm-up
  EXPECT_NEAR(records.front().epsilon, 1.0 - 0.95 * 396.0 / 1600.0, 1e-9);
  EXPECT_NEAR(records.back().epsilon, 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(generic.back().clip_epsilon, records.back().epsilon);
  EXPECT_EQ(records.front().gradient_steps, 0);
  EXPECT_TRUE(std::isnan(records.front().loss));
  EXPECT_EQ(records.back().gradient_steps, 100);
  EXPECT_GE(records.back().target_updates, 1);
  EXPECT_TRUE(std::isfinite(records.back().loss));
  EXPECT_DOUBLE_EQ(generic.back().value_loss, records.back().loss);
  // Q of the chosen actions approaches 1 + 0.5·1 + ... ≈ 2 for a survivor
  EXPECT_GT(records.back().mean_q, 0.8);

  const auto policy = Policy::Load(dir / Trainer::kCheckpointFile);
  EXPECT_EQ(policy->num_discrete_actions(), 3);
  BarChoiceEnv env;
  const EvaluationResult eval = EvaluatePolicy(*policy, env, {.episodes = 20, .seed = 3});
  EXPECT_GE(eval.mean_return, 8.0);
  for (const EvaluatedEpisode& e : eval.episodes) EXPECT_LE(e.episode_return, 10.0);
  // training returns rose from the random level
  ASSERT_GT(returns.size(), 200u);
  double early = 0, late = 0;
  for (size_t i = 0; i < 100; ++i) {
    early += returns[i] / 100;
    late += returns[returns.size() - 1 - i] / 100;
  }
  EXPECT_LT(early, 2.0);
  EXPECT_GT(late, early + 3.0);

  // episodes.csv has the PPO trainer's columns; updates.csv D3QN's own
  std::istringstream episodes(ReadFile(dir / Trainer::kEpisodesFile));
  std::string header;
  std::getline(episodes, header);
  EXPECT_EQ(header,
            "episode,env_steps,update,env,return,length,collision,truncated,mean_v_mps,"
            "mean_abs_omega_radps");
  std::istringstream updates(ReadFile(dir / Trainer::kUpdatesFile));
  std::getline(updates, header);
  EXPECT_THAT(header, HasSubstr("loss,mean_q,epsilon,learning_rate"));
  int rows = 0;
  for (std::string line; std::getline(updates, line);) rows += line.empty() ? 0 : 1;
  EXPECT_EQ(rows, 8);
}

TEST(D3qnTrainerTest, CheckpointRoundTripGivesTheSameQValuesAndGreedyActions) {
  const NetworkOptions network = SmallQNetwork(BarChoiceEnv::kPositions);
  internal::QAgent a(network, D3qnOptions{}, kInput, 1);
  Checkpoint c;
  c.options.network = network;
  c.input = kInput;
  c.env_channels = 3;
  c.progress = {.updates = 2, .env_steps = 800, .episodes = 9, .elapsed_s = 1.0};
  std::ostringstream text;
  text << std::mt19937_64(5);
  c.trainer_rng = text.str();
  c.tensors = a.ExportTensors(true);
  const auto dir = TempDir("roundtrip");
  SaveCheckpoint(dir / "q.ckpt", c);

  // a second agent with other weights takes everything (online, target, Adam) exactly
  internal::QAgent b(network, D3qnOptions{}, kInput, 2);
  b.ImportTensors(LoadCheckpoint(dir / "q.ckpt").tensors, "q.ckpt");
  const std::vector<NamedTensor> exported_a = a.ExportTensors(true);
  const std::vector<NamedTensor> exported_b = b.ExportTensors(true);
  ASSERT_EQ(exported_a.size(), exported_b.size());
  for (size_t i = 0; i < exported_a.size(); ++i) {
    EXPECT_EQ(exported_a[i].name, exported_b[i].name);
    EXPECT_EQ(exported_a[i].values, exported_b[i].values) << exported_a[i].name;
  }

  // the Policy loads it, acts greedily in Q, and reports the same Q values as the agent
  const auto policy = Policy::Load(dir / "q.ckpt");
  EXPECT_EQ(policy->num_discrete_actions(), 3);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Observation obs;
  obs.Resize(policy->env_spec());
  for (int trial = 0; trial < 20; ++trial) {
    for (float& x : obs.image) x = u(rng);
    for (float& x : obs.state) x = u(rng);
    policy->Reset();
    const Action action = policy->Act(obs);
    std::vector<float> q(3);
    a.Act(obs.image.data(), obs.state.data(), 1, q.data());
    EXPECT_EQ(policy->last_q_values(), q);
    EXPECT_EQ(action.discrete, std::max_element(q.begin(), q.end()) - q.begin());
    EXPECT_FLOAT_EQ(static_cast<float>(policy->last_value()),
                    *std::max_element(q.begin(), q.end()));
  }

  // a ppo policy's trunk transfers into the Q network by name (8 tensors: 4 convs' weights and
  // biases); the V and A heads are not in it
  NetworkOptions ppo = network;
  ppo.algo = Algo::kPpo;
  internal::Agent source(ppo, PpoOptions{}, kInput, 3);
  const TransferReport report = b.TransferFrom(source.ExportTensors(false));
  EXPECT_EQ(report.copied, 8);
  EXPECT_EQ(report.skipped, static_cast<int>(exported_a.size() / 5) - 8);
  for (const std::string& name : report.copied_names) EXPECT_EQ(name.rfind("net.conv", 0), 0u);
}

TEST(D3qnTrainerTest, StopThenResumeContinuesTheRunWithAnEmptyReplay) {
  const auto dir = TempDir("resume");
  TrainerOptions o = SmallD3qnRun(1600);
  o.run_dir = dir.string();
  {
    D3qnTrainer first(o, BarFactory());
    first.Run();
    EXPECT_EQ(first.progress().updates, 4);
  }
  o.total_steps = 2400;
  o.resume = true;
  o.seed = 99;  // ignored on resume: the checkpoint's seed is the run's
  std::vector<EpisodeStats> episodes;
  D3qnTrainer resumed(o, BarFactory(),
                      {.on_episode = [&](const EpisodeStats& e) { episodes.push_back(e); },
                       .on_update = {},
                       .on_gradient_step = {}});
  EXPECT_TRUE(resumed.resumed());
  EXPECT_EQ(resumed.options().seed, 7u);
  EXPECT_EQ(resumed.progress().updates, 4);
  EXPECT_EQ(resumed.replay_size(), 0);  // the replay is not saved
  const RunSummary summary = resumed.Run();
  EXPECT_EQ(summary.progress.updates, 6);
  EXPECT_EQ(summary.progress.env_steps, 2400);
  EXPECT_EQ(summary.steps_this_run, 800);
  ASSERT_FALSE(episodes.empty());
  const int64_t first_episode = episodes.front().episode;
  // episodes.csv: one row per episode index, no duplicates across the resume
  std::istringstream csv(ReadFile(dir / Trainer::kEpisodesFile));
  std::string line;
  std::getline(csv, line);
  int64_t expected = 0;
  while (std::getline(csv, line)) {
    if (line.empty()) continue;
    EXPECT_EQ(std::stoll(line.substr(0, line.find(','))), expected) << line;
    ++expected;
  }
  EXPECT_EQ(expected, summary.progress.episodes);
  EXPECT_GT(first_episode, 0);
}

TEST(D3qnTrainerTest, MakeTrainingRunPicksTheTrainerByAlgo) {
  TrainerOptions o = SmallD3qnRun(400);
  const std::unique_ptr<TrainingRun> run = MakeTrainingRun(o, BarFactory());
  EXPECT_NE(dynamic_cast<D3qnTrainer*>(run.get()), nullptr);
  EXPECT_EQ(run->network_summary().layers.back().name, "advantage.2");
  // rppo / ppo / conv go to the PPO trainer
  TrainerOptions rppo;
  rppo.num_envs = 2;
  rppo.network.hidden_sizes = {16};
  const std::unique_ptr<TrainingRun> ppo_run = MakeTrainingRun(rppo, [](int) {
    return std::make_unique<BrightTargetEnv>(
        BrightTargetOptions{.channels = 3, .height = 36, .width = 48});
  });
  EXPECT_EQ(dynamic_cast<D3qnTrainer*>(ppo_run.get()), nullptr);
  EXPECT_EQ(ppo_run->network_summary().layers.back().name, "log_std");

  // the PPO trainer refuses d3qn; the D3QN trainer refuses continuous-only envs and a
  // Q head that does not match the env's actions
  EXPECT_THAT([&] { Trainer ppo(o, BarFactory()); },
              ThrowsMessage<InputError>(HasSubstr("d3qn is a Q network")));
  EXPECT_THAT(
      [&] {
        D3qnTrainer d(o, [](int) {
          return std::make_unique<BrightTargetEnv>(
              BrightTargetOptions{.channels = 3, .height = 36, .width = 48});
        });
      },
      ThrowsMessage<InputError>(HasSubstr("no discrete actions")));
  TrainerOptions wrong = o;
  wrong.network.num_actions = 15;
  EXPECT_THAT([&] { D3qnTrainer d(wrong, BarFactory()); },
              ThrowsMessage<InputError>(HasSubstr("set network.num_actions to 3")));
  TrainerOptions ppo = o;
  ppo.network.algo = Algo::kPpo;
  EXPECT_THAT([&] { D3qnTrainer d(ppo, BarFactory()); },
              ThrowsMessage<InputError>(HasSubstr("trains d3qn")));
}

TEST(D3qnOptionsTest, JsonRoundTripAndStrictness) {
  TrainerOptions o;
  o.network.algo = ParseAlgo("d3qn");
  o.network.num_actions = 9;
  o.d3qn.replay_capacity = 1234;
  o.d3qn.target_tau = 0.005;
  o.d3qn.double_q = false;
  o.d3qn.epsilon_final = 0.02;
  const TrainerOptions back = TrainerOptionsFromJson(ToJson(o), "test");
  EXPECT_EQ(back.network.algo, Algo::kD3qn);
  EXPECT_EQ(ToString(back.network.algo), "d3qn");
  EXPECT_EQ(back.network.num_actions, 9);
  EXPECT_EQ(back.d3qn.replay_capacity, 1234);
  EXPECT_DOUBLE_EQ(back.d3qn.target_tau, 0.005);
  EXPECT_FALSE(back.d3qn.double_q);
  EXPECT_DOUBLE_EQ(back.d3qn.epsilon_final, 0.02);
  EXPECT_EQ(ToJson(back), ToJson(o));

  nlohmann::json bad = ToJson(o);
  bad["d3qn"]["replay_size"] = 5;
  EXPECT_THAT([&] { TrainerOptionsFromJson(bad, "run.json"); },
              ThrowsMessage<InputError>(HasSubstr("replay_size")));
  TrainerOptions invalid;
  invalid.d3qn.epsilon_final = 1.5;
  EXPECT_THAT([&] { Validate(invalid); },
              ThrowsMessage<InputError>(HasSubstr("d3qn.epsilon_final")));
}

}  // namespace
}  // namespace asl::rl
