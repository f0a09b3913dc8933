#include "rl/d3qn_trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <mutex>
#include <optional>

#include "common/assert.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "rl/ppo_math.h"

#include "q_agent.h"
#include "replay_buffer.h"
#include "training_common.h"
#include "worker_pool.h"

namespace asl::rl {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// the same columns as the PPO trainer's, so the same plotting reads both
constexpr const char* kEpisodesHeader =
    "episode,env_steps,update,env,return,length,collision,truncated,mean_v_mps,"
    "mean_abs_omega_radps";
constexpr const char* kUpdatesHeader =
    "update,env_steps,episodes,loss,mean_q,epsilon,learning_rate,grad_norm,gradient_steps,"
    "skipped_steps,target_updates,replay_size,trunk_frozen,mean_return,steps_per_s,"
    "collect_steps_per_s,learner_gflops";

// One environment with its observation buffers and episode accumulators. Touched only by its
// home worker thread during a step, and by the training thread between steps.
struct Slot {
  std::unique_ptr<Env> env;
  Observation obs;             // the Env's latest frame
  std::vector<float> stacked;  // frame_stack frames, oldest first (the network's image)
  std::mt19937_64 seed_rng;    // episode seeds
  Action action;
  StepResult result;
  bool ended = false;
  double episode_return = 0.0;
  int length = 0;
  double sum_v = 0.0, sum_abs_omega = 0.0;
};

}  // namespace

UpdateStats ToUpdateStats(const D3qnUpdateStats& d) {
  UpdateStats u;
  u.update = d.update;
  u.env_steps = d.env_steps;
  u.episodes = d.episodes;
  u.value_loss = std::isfinite(d.loss) ? d.loss : 0.0;
  u.clip_epsilon = d.epsilon;
  u.learning_rate = d.learning_rate;
  u.grad_norm = d.grad_norm;
  u.trunk_frozen = d.trunk_frozen;
  u.mean_return = d.mean_return;
  u.steps_per_s = d.steps_per_s;
  u.collect_steps_per_s = d.collect_steps_per_s;
  u.learner_gflops = d.learner_gflops;
  return u;
}

struct D3qnTrainer::Impl {
  TrainerOptions options;
  EnvFactory make_env;
  TrainerCallbacks callbacks;
  std::function<void(const D3qnUpdateStats&)> on_d3qn_update;
  ObservationSpec env_spec;
  nlohmann::json recorded_env;  ///< env 0's recorded_options(), written into every checkpoint
  NetworkInput input;
  int frame_size = 0;  // floats per Env frame
  int image_size = 0;  // floats per stacked image
  int num_actions = 0;
  std::unique_ptr<internal::WorkerPool> pool;
  std::vector<Slot> slots;
  std::unique_ptr<internal::QAgent> agent;
  std::unique_ptr<internal::ReplayBuffer> replay;
  std::mt19937_64 rng;
  TransferReport transfer;
  bool resumed = false;
  double flops_per_sample = 0.0;  // forward
  int64_t last_target_update_steps = 0;

  // progress at the last completed update, and live counters
  mutable std::mutex progress_mutex;
  TrainingProgress progress;
  int64_t live_steps = 0;
  int64_t live_episodes = 0;

  // start / pause / stop, and the thread of Start()
  internal::RunControl control;

  std::ofstream episodes_csv, updates_csv;

  std::filesystem::path RunPath(const char* file) const {
    return std::filesystem::path(options.run_dir) / file;
  }

  void PushFrame(Slot& slot, bool fill) const {
    const size_t frame = static_cast<size_t>(frame_size);
    const int k = options.observation.frame_stack;
    if (fill) {
      for (int i = 0; i < k; ++i) {
        std::copy(slot.obs.image.begin(), slot.obs.image.end(), slot.stacked.begin() + i * frame);
      }
    } else {
      std::copy(slot.stacked.begin() + frame, slot.stacked.end(), slot.stacked.begin());
      std::copy(slot.obs.image.begin(), slot.obs.image.end(),
                slot.stacked.begin() + (k - 1) * frame);
    }
  }

  void ResetSlot(Slot& slot) {
    slot.env->Reset(slot.seed_rng(), slot.obs);
    ASL_DEMAND(slot.obs.image.size() == static_cast<size_t>(frame_size));
    PushFrame(slot, true);
    slot.ended = false;
    slot.episode_return = 0.0;
    slot.length = 0;
    slot.sum_v = slot.sum_abs_omega = 0.0;
  }

  void StepSlot(Slot& slot) {
    slot.result = slot.env->Step(slot.action, slot.obs);
    ASL_DEMAND(slot.obs.image.size() == static_cast<size_t>(frame_size));
    // the task's return, without training shaping (StepInfo::shaping_reward)
    slot.episode_return += slot.result.reward - slot.result.info.shaping_reward;
    slot.length += 1;
    slot.sum_v += slot.result.info.v_mps;
    slot.sum_abs_omega += std::abs(slot.result.info.omega_radps);
    slot.ended = slot.result.terminated || slot.result.truncated;
    PushFrame(slot, false);
  }

  // the state vector the network sees (the Env's may be longer, or unused)
  const float* StateOf(const Slot& slot) const {
    return input.state_size > 0 ? slot.obs.state.data() : nullptr;
  }

  void OpenCsvs(bool resuming) {
    if (options.run_dir.empty()) return;
    std::filesystem::create_directories(options.run_dir);
    const auto episodes_path = RunPath(Trainer::kEpisodesFile);
    const auto updates_path = RunPath(Trainer::kUpdatesFile);
    if (resuming) {
      internal::TruncateCsv(episodes_path, kEpisodesHeader, 2, progress.updates);
      internal::TruncateCsv(updates_path, kUpdatesHeader, 0, progress.updates + 1);
    } else {
      WriteFileAtomically(episodes_path, std::string(kEpisodesHeader) + "\n");
      WriteFileAtomically(updates_path, std::string(kUpdatesHeader) + "\n");
    }
    episodes_csv.open(episodes_path, std::ios::app);
    updates_csv.open(updates_path, std::ios::app);
    if (!episodes_csv || !updates_csv) {
      throw InputError(options.run_dir + ": cannot append to the CSV files (check permissions)");
    }
  }

  Checkpoint MakeCheckpoint() const {
    Checkpoint c;
    c.options = options;
    c.input = input;
    c.env_channels = env_spec.channels;
    {
      std::lock_guard lock(progress_mutex);
      c.progress = progress;
    }
    c.trainer_rng = internal::RngToText(rng);
    for (const Slot& slot : slots) c.env_rngs.push_back(internal::RngToText(slot.seed_rng));
    c.tensors = agent->ExportTensors(true);
    c.transfer = transfer;
    c.env = recorded_env;
    return c;
  }

  /// The run's checkpoint after update `update` (also kept when that update is due), or at
  /// the end of the run (`update` 0: never kept, the last due update already was).
  void WriteCheckpoint(int64_t update) {
    if (options.run_dir.empty()) return;
    internal::WriteRunCheckpoint(options, update, MakeCheckpoint());
  }

  double Epsilon(int64_t steps) const {
    const D3qnOptions& d = options.d3qn;
    const double decay_steps = d.epsilon_decay_fraction * double(options.total_steps);
    if (decay_steps <= 0) return d.epsilon_final;
    return LinearSchedule(d.epsilon_start, d.epsilon_final, double(steps) / decay_steps);
  }

  void ReportEpisode(const Slot& slot, int n, int64_t steps_now, double& return_sum,
                     int& return_count) {
    EpisodeStats e;
    {
      std::lock_guard lock(progress_mutex);
      e.episode = live_episodes++;
      e.update = progress.updates;
    }
    e.env_steps = steps_now;
    e.env_index = n;
    e.episode_return = slot.episode_return;
    e.length = slot.length;
    e.collision = slot.result.collision;
    e.truncated = slot.result.truncated;
    e.mean_v_mps = slot.length > 0 ? slot.sum_v / slot.length : 0.0;
    e.mean_abs_omega_radps = slot.length > 0 ? slot.sum_abs_omega / slot.length : 0.0;
    return_sum += e.episode_return;
    ++return_count;
    if (episodes_csv.is_open()) {
      episodes_csv << e.episode << ',' << e.env_steps << ',' << e.update << ',' << e.env_index
                   << ',' << e.episode_return << ',' << e.length << ',' << int(e.collision) << ','
                   << int(e.truncated) << ',' << e.mean_v_mps << ',' << e.mean_abs_omega_radps
                   << '\n';
      episodes_csv.flush();
    }
    if (callbacks.on_episode) callbacks.on_episode(e);
  }

  RunSummary Run();
};

RunSummary D3qnTrainer::Impl::Run() {
  const D3qnOptions& d = options.d3qn;
  const int n_envs = options.num_envs;
  const int s = input.state_size;
  std::vector<float> batch_images(static_cast<size_t>(n_envs) * image_size);
  std::vector<float> batch_states(static_cast<size_t>(n_envs) * s);
  std::vector<float> q(static_cast<size_t>(n_envs) * num_actions);
  std::vector<char> explore(n_envs);
  std::vector<int> ended_envs;
  internal::ReplayBatch sample;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> random_action(0, num_actions - 1);

  RunSummary summary;
  const std::function<void(int)> step_task = [&](int worker) {
    for (int n = worker; n < n_envs; n += pool->workers()) StepSlot(slots[n]);
  };
  const std::function<void(int)> reset_task = [&](int worker) {
    for (int n = worker; n < n_envs; n += pool->workers()) {
      if (slots[n].ended) ResetSlot(slots[n]);
    }
  };
  const std::function<void(int)> reset_all_task = [&](int worker) {
    for (int n = worker; n < n_envs; n += pool->workers()) ResetSlot(slots[n]);
  };
  // every Run starts fresh episodes, and the replay streams with them
  pool->Run(reset_all_task);
  for (int n = 0; n < n_envs; ++n) {
    replay->BeginEpisode(n, slots[n].obs.image.data(), slots[n].obs.state.data());
  }
  // learning starts (again, after a resume) once the replay holds the warm-up
  const int64_t learning_starts = std::max<int64_t>(
      std::min<int64_t>(d.warmup_steps, replay->frames_per_env() * n_envs / 2), 1);
  int64_t steps_since_training = 0;

  while (true) {
    TrainingProgress start;
    {
      std::lock_guard lock(progress_mutex);
      start = progress;
    }
    if (start.env_steps >= options.total_steps) break;
    if (control.CheckControl()) {
      summary.stopped = true;
      break;
    }
    const bool freeze_trunk = !options.transfer.source_checkpoint.empty() &&
                              start.updates < options.transfer.freeze_trunk_updates;
    const double learning_rate =
        LinearSchedule(d.learning_rate, d.learning_rate_final,
                       double(start.env_steps) / double(options.total_steps));

    // one chunk: collect with ε-greedy, learn every train_every_steps
    double collect_seconds = 0.0, learn_seconds = 0.0;
    double return_sum = 0.0, loss_sum = 0.0, q_sum = 0.0, grad_sum = 0.0;
    int return_count = 0, gradient_steps = 0, skipped = 0, target_updates = 0;
    int64_t learned_samples = 0, chunk_steps = 0;
    double epsilon = Epsilon(start.env_steps);
    while (chunk_steps < d.steps_per_update &&
           start.env_steps + chunk_steps < options.total_steps) {
      if (control.CheckControl()) {
        summary.stopped = true;
        break;
      }
      const auto collect_start = Clock::now();
      int64_t steps_before;
      {
        std::lock_guard lock(progress_mutex);
        steps_before = live_steps;
      }
      epsilon = Epsilon(steps_before);
      bool any_greedy = false;
      for (int n = 0; n < n_envs; ++n) {
        explore[n] = unit(rng) < epsilon;
        any_greedy = any_greedy || !explore[n];
      }
      if (any_greedy) {
        for (int n = 0; n < n_envs; ++n) {
          std::copy(slots[n].stacked.begin(), slots[n].stacked.end(),
                    batch_images.begin() + static_cast<size_t>(n) * image_size);
          if (s > 0) std::copy_n(slots[n].obs.state.data(), s, batch_states.data() + n * s);
        }
        internal::QAgent::SetThreads(options.inference_threads);
        agent->Act(batch_images.data(), batch_states.data(), n_envs, q.data());
      }
      for (int n = 0; n < n_envs; ++n) {
        int action = 0;
        if (explore[n]) {
          action = random_action(rng);
        } else {
          const float* row = q.data() + static_cast<size_t>(n) * num_actions;
          action = static_cast<int>(std::max_element(row, row + num_actions) - row);
        }
        slots[n].action = Action{};
        slots[n].action.discrete = action;
      }
      pool->Run(step_task);

      // the transitions (the obs after a last step is the episode's final one), episodes
      for (int n = 0; n < n_envs; ++n) {
        const Slot& slot = slots[n];
        replay->AddStep(n, slot.action.discrete, static_cast<float>(slot.result.reward),
                        slot.result.terminated, slot.obs.image.data(), slot.obs.state.data());
      }
      int64_t steps_now;
      {
        std::lock_guard lock(progress_mutex);
        live_steps += n_envs;
        steps_now = live_steps;
      }
      chunk_steps += n_envs;
      ended_envs.clear();
      for (int n = 0; n < n_envs; ++n) {
        if (!slots[n].ended) continue;
        ended_envs.push_back(n);
        ReportEpisode(slots[n], n, steps_now, return_sum, return_count);
      }
      if (!ended_envs.empty()) {
        pool->Run(reset_task);
        for (int n : ended_envs) {
          replay->BeginEpisode(n, slots[n].obs.image.data(), slots[n].obs.state.data());
        }
      }
      collect_seconds += SecondsSince(collect_start);

      // learn
      steps_since_training += n_envs;
      if (replay->size() < learning_starts) {
        steps_since_training = 0;
        continue;
      }
      const auto learn_start = Clock::now();
      internal::QAgent::SetThreads(options.learner_threads);
      while (steps_since_training >= d.train_every_steps) {
        steps_since_training -= d.train_every_steps;
        for (int g = 0; g < d.gradient_steps; ++g) {
          replay->Sample(d.batch_size, rng, sample);
          internal::QBatchView view;
          view.size = d.batch_size;
          view.images = sample.images.data();
          view.states = s > 0 ? sample.states.data() : nullptr;
          view.actions = sample.actions.data();
          view.rewards = sample.rewards.data();
          view.terminal = sample.terminal.data();
          view.next_images = sample.next_images.data();
          view.next_states = s > 0 ? sample.next_states.data() : nullptr;
          const internal::QLearnerStats learned = agent->Learn(view, learning_rate, freeze_trunk);
          learned_samples += learned.samples;
          if (learned.skipped) {
            ++skipped;
            continue;
          }
          ++gradient_steps;
          loss_sum += learned.loss;
          q_sum += learned.mean_q;
          grad_sum += learned.grad_norm;
          if (d.target_tau > 0) agent->UpdateTarget(d.target_tau);
        }
      }
      if (d.target_tau <= 0 &&
          steps_now - last_target_update_steps >= d.target_update_every_steps) {
        agent->UpdateTarget(1.0);
        last_target_update_steps = steps_now;
        ++target_updates;
      }
      learn_seconds += SecondsSince(learn_start);
    }
    if (chunk_steps == 0) break;  // stopped before the chunk's first step

    // bookkeeping: one update record per chunk
    D3qnUpdateStats u;
    {
      std::lock_guard lock(progress_mutex);
      progress.updates += 1;
      progress.env_steps = live_steps;
      progress.episodes = live_episodes;
      progress.elapsed_s += collect_seconds + learn_seconds;
      u.update = progress.updates;
      u.env_steps = progress.env_steps;
      u.episodes = progress.episodes;
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // forward + backward on s (3×), plus the target's and (double DQN) the online forward on s'
    const double passes = d.double_q ? 5.0 : 4.0;
    const double learner_flops = passes * flops_per_sample * double(learned_samples);
    u.loss = gradient_steps > 0 ? loss_sum / gradient_steps : nan;
    u.mean_q = gradient_steps > 0 ? q_sum / gradient_steps : nan;
    u.epsilon = epsilon;
    u.learning_rate = learning_rate;
    u.grad_norm = gradient_steps > 0 ? grad_sum / gradient_steps : 0.0;
    u.gradient_steps = gradient_steps;
    u.skipped_steps = skipped;
    u.target_updates = target_updates;
    u.replay_size = replay->size();
    u.trunk_frozen = freeze_trunk;
    u.mean_return = return_count > 0 ? return_sum / return_count : nan;
    u.steps_per_s = double(chunk_steps) / std::max(collect_seconds + learn_seconds, 1e-9);
    u.collect_steps_per_s = double(chunk_steps) / std::max(collect_seconds, 1e-9);
    u.learner_gflops = learn_seconds > 0 ? learner_flops / learn_seconds / 1e9 : 0.0;
    summary.collect_seconds += collect_seconds;
    summary.update_seconds += learn_seconds;
    summary.steps_this_run += chunk_steps;
    summary.learner_gflops += learner_flops;  // divided at the end
    if (updates_csv.is_open()) {
      updates_csv << u.update << ',' << u.env_steps << ',' << u.episodes << ',' << u.loss << ','
                  << u.mean_q << ',' << u.epsilon << ',' << u.learning_rate << ',' << u.grad_norm
                  << ',' << u.gradient_steps << ',' << u.skipped_steps << ',' << u.target_updates
                  << ',' << u.replay_size << ',' << int(u.trunk_frozen) << ',' << u.mean_return
                  << ',' << u.steps_per_s << ',' << u.collect_steps_per_s << ',' << u.learner_gflops
                  << '\n';
      updates_csv.flush();
    }
    if (on_d3qn_update) on_d3qn_update(u);
    if (callbacks.on_update) callbacks.on_update(ToUpdateStats(u));
    if (u.update % options.checkpoint_every_updates == 0 ||
        internal::KeepsCheckpointAt(options, u.update)) {
      WriteCheckpoint(u.update);
    }
    if (summary.stopped) break;
  }

  WriteCheckpoint(0);
  summary.progress = progress;
  const double total_seconds = summary.collect_seconds + summary.update_seconds;
  summary.env_steps_per_s = total_seconds > 0 ? summary.steps_this_run / total_seconds : 0.0;
  summary.collect_steps_per_s =
      summary.collect_seconds > 0 ? summary.steps_this_run / summary.collect_seconds : 0.0;
  summary.learner_gflops =
      summary.update_seconds > 0 ? summary.learner_gflops / summary.update_seconds / 1e9 : 0.0;
  return summary;
}

D3qnTrainer::D3qnTrainer(const TrainerOptions& options_in, EnvFactory make_env,
                         TrainerCallbacks callbacks,
                         std::function<void(const D3qnUpdateStats&)> on_d3qn_update)
    : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.options = options_in;
  im.make_env = std::move(make_env);
  im.callbacks = std::move(callbacks);
  im.on_d3qn_update = std::move(on_d3qn_update);
  ThrowUnless(static_cast<bool>(im.make_env), "D3qnTrainer: no environment factory given");

  // resume: the run's identity (network, observation, D3QN options, seed) is its checkpoint's
  std::optional<Checkpoint> resume_from;
  const auto checkpoint_path = std::filesystem::path(im.options.run_dir) / Trainer::kCheckpointFile;
  if (im.options.resume && !im.options.run_dir.empty() &&
      std::filesystem::exists(checkpoint_path)) {
    resume_from = LoadCheckpoint(checkpoint_path);
    if (resume_from->options.network.algo != Algo::kD3qn) {
      throw InputError(checkpoint_path.string() + ": the run trains " +
                       ToString(resume_from->options.network.algo) +
                       ", not d3qn (resume it with its own --algo, or start a new --out)");
    }
    TrainerOptions merged = resume_from->options;
    merged.total_steps = im.options.total_steps;
    merged.actor_threads = im.options.actor_threads;
    merged.learner_threads = im.options.learner_threads;
    merged.inference_threads = im.options.inference_threads;
    merged.checkpoint_every_updates = im.options.checkpoint_every_updates;
    merged.keep_checkpoint_every_updates = im.options.keep_checkpoint_every_updates;
    merged.run_dir = im.options.run_dir;
    merged.resume = true;
    im.options = merged;
  }
  Validate(im.options);
  const TrainerOptions& o = im.options;
  if (o.network.algo != Algo::kD3qn) {
    throw InputError("D3qnTrainer: network.algo is '" + ToString(o.network.algo) +
                     "' (the D3QN trainer trains d3qn; use rl::MakeTrainingRun to pick the "
                     "trainer by algo)");
  }
  im.rng.seed(o.seed);

  // the envs, each created on its home thread
  im.pool = std::make_unique<internal::WorkerPool>(std::min(o.actor_threads, o.num_envs));
  im.slots.resize(o.num_envs);
  im.pool->Run([&](int worker) {
    for (int n = worker; n < o.num_envs; n += im.pool->workers()) {
      im.slots[n].env = im.make_env(n);
      ThrowUnless(im.slots[n].env != nullptr, "D3qnTrainer: the env factory returned no env");
    }
  });
  im.env_spec = im.slots[0].env->observation_spec();
  im.recorded_env = im.slots[0].env->recorded_options();
  im.num_actions = im.slots[0].env->num_discrete_actions();
  for (int n = 1; n < o.num_envs; ++n) {
    ThrowUnless(im.slots[n].env->observation_spec() == im.env_spec &&
                    im.slots[n].env->num_discrete_actions() == im.num_actions,
                "D3qnTrainer: env " + std::to_string(n) +
                    " has a different observation spec or action count from env 0 (all envs "
                    "must match)");
  }
  if (im.num_actions <= 0) {
    throw InputError(
        "D3qnTrainer: the env has no discrete actions (num_discrete_actions() is 0); d3qn needs "
        "a discrete action set such as the exploration env's 3 v x 5 omega grid");
  }
  if (im.num_actions != o.network.num_actions) {
    throw InputError(
        "training options: network.num_actions: is " + std::to_string(o.network.num_actions) +
        " but the env has " + std::to_string(im.num_actions) +
        " discrete actions (set network.num_actions to " + std::to_string(im.num_actions) + ")");
  }
  im.frame_size = im.env_spec.image_size();
  im.image_size = im.frame_size * o.observation.frame_stack;
  im.input = {.channels = im.env_spec.channels * o.observation.frame_stack,
              .height = im.env_spec.height,
              .width = im.env_spec.width,
              .state_size = o.observation.use_state ? im.env_spec.state_size : 0};
  for (int n = 0; n < o.num_envs; ++n) {
    Slot& slot = im.slots[n];
    slot.obs.Resize(im.env_spec);
    slot.stacked.assign(static_cast<size_t>(im.image_size), 0.0f);
    slot.seed_rng.seed(internal::EnvSeed(o.seed, n));
  }
  im.replay = std::make_unique<internal::ReplayBuffer>(internal::ReplayLayout{
      .envs = o.num_envs,
      .frame_size = im.frame_size,
      .frame_stack = o.observation.frame_stack,
      .state_size = im.input.state_size,
      .capacity = std::max<int64_t>(o.d3qn.replay_capacity, 2 * o.num_envs)});

  // the networks: fresh, resumed or transferred
  im.agent = std::make_unique<internal::QAgent>(o.network, o.d3qn, im.input, im.rng());
  im.flops_per_sample = static_cast<double>(im.agent->Describe().flops);
  if (resume_from) {
    const std::string source = checkpoint_path.string();
    internal::CheckResumeMatches(*resume_from, im.input, o.num_envs, source);
    im.agent->ImportTensors(resume_from->tensors, source);
    internal::RngFromText(im.rng, resume_from->trainer_rng, source);
    for (int n = 0; n < o.num_envs; ++n) {
      internal::RngFromText(im.slots[n].seed_rng, resume_from->env_rngs[n], source);
    }
    im.progress = resume_from->progress;
    im.transfer = resume_from->transfer;
    im.resumed = true;
  } else if (!o.transfer.source_checkpoint.empty()) {
    const Checkpoint source = LoadCheckpoint(o.transfer.source_checkpoint);
    im.transfer =
        im.agent->TransferFrom(source.tensors, internal::FramesOf(source, im.env_spec, o),
                               o.transfer.source_weight, internal::FreshTensors(o.transfer));
  }
  im.live_steps = im.progress.env_steps;
  im.live_episodes = im.progress.episodes;
  im.last_target_update_steps = im.progress.env_steps;
  im.OpenCsvs(im.resumed);
}

D3qnTrainer::~D3qnTrainer() { impl_->control.Shutdown(); }

RunSummary D3qnTrainer::Run() { return impl_->Run(); }

void D3qnTrainer::Start() {
  impl_->control.Start([this] { return impl_->Run(); });
}

RunSummary D3qnTrainer::Wait() { return impl_->control.Wait(); }

RunSummary D3qnTrainer::Stop() {
  RequestStop();
  return Wait();
}

void D3qnTrainer::Pause() { impl_->control.Pause(); }
void D3qnTrainer::Continue() { impl_->control.Continue(); }
void D3qnTrainer::RequestStop() { impl_->control.RequestStop(); }
bool D3qnTrainer::paused() const { return impl_->control.paused(); }

TrainingProgress D3qnTrainer::progress() const {
  std::lock_guard lock(impl_->progress_mutex);
  return impl_->progress;
}

const TrainerOptions& D3qnTrainer::options() const { return impl_->options; }
const NetworkInput& D3qnTrainer::network_input() const { return impl_->input; }
NetworkSummary D3qnTrainer::network_summary() const { return impl_->agent->Describe(); }
const TransferReport& D3qnTrainer::transfer_report() const { return impl_->transfer; }
bool D3qnTrainer::resumed() const { return impl_->resumed; }
int64_t D3qnTrainer::replay_size() const { return impl_->replay->size(); }

void D3qnTrainer::SaveCheckpoint(const std::filesystem::path& path) const {
  ASL_DEMAND(!impl_->control.started());
  asl::rl::SaveCheckpoint(path, impl_->MakeCheckpoint());
}

}  // namespace asl::rl
