#include "rl/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>

#include "common/assert.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "rl/ppo_math.h"

#include "agent.h"
#include "training_common.h"
#include "worker_pool.h"

namespace asl::rl {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

constexpr const char* kEpisodesHeader =
    "episode,env_steps,update,env,return,length,collision,truncated,mean_v_mps,"
    "mean_abs_omega_radps";
constexpr const char* kUpdatesHeader =
    "update,env_steps,episodes,policy_loss,value_loss,entropy,clip_epsilon,learning_rate,"
    "approx_kl,clip_fraction,explained_variance,grad_norm,nan_restored,trunk_frozen,mean_return,"
    "steps_per_s,collect_steps_per_s,learner_gflops";

}  // namespace

// One environment with its observation buffers and episode accumulators. Touched only by its
// home worker thread during a step, and by the training thread between steps.
struct EnvSlot {
  std::unique_ptr<Env> env;
  Observation obs;                   // the Env's latest frame
  std::vector<float> stacked;        // frame_stack frames, oldest first (the network's image)
  std::vector<float> final_stacked;  // at a truncation: the stacked final observation
  std::vector<float> final_state;
  std::mt19937_64 seed_rng;  // episode seeds
  Action action;
  StepResult result;
  bool ended = false;
  double episode_return = 0.0;
  int length = 0;
  double sum_v = 0.0, sum_abs_omega = 0.0;
};

struct Trainer::Impl {
  TrainerOptions options;
  EnvFactory make_env;
  TrainerCallbacks callbacks;
  ObservationSpec env_spec;
  nlohmann::json recorded_env;  ///< env 0's recorded_options(), written into every checkpoint
  NetworkInput input;
  int frame_size = 0;  // floats per Env frame
  int image_size = 0;  // floats per stacked image
  std::unique_ptr<internal::WorkerPool> pool;
  std::vector<EnvSlot> slots;
  std::unique_ptr<internal::Agent> agent;
  std::mt19937_64 rng;
  TransferReport transfer;
  bool resumed = false;
  double flops_per_sample = 0.0;  // forward

  // progress at the last completed update, and live counters
  mutable std::mutex progress_mutex;
  TrainingProgress progress;
  int64_t live_steps = 0;
  int64_t live_episodes = 0;

  // start / pause / stop, and the thread of Start()
  internal::RunControl control;

  // rollout storage, time-major (t·N + n)
  std::vector<float> images, states, actions, log_probs, values, advantages, returns;
  GaeInput gae;

  std::ofstream episodes_csv, updates_csv;

  std::filesystem::path RunPath(const char* file) const {
    return std::filesystem::path(options.run_dir) / file;
  }

  void PushFrame(EnvSlot& slot, bool fill) {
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

  void ResetSlot(EnvSlot& slot) {
    slot.env->Reset(slot.seed_rng(), slot.obs);
    ASL_DEMAND(slot.obs.image.size() == static_cast<size_t>(frame_size));
    PushFrame(slot, true);
    slot.episode_return = 0.0;
    slot.length = 0;
    slot.sum_v = slot.sum_abs_omega = 0.0;
  }

  // Steps env slot n (on its home thread).
  void StepSlot(EnvSlot& slot) {
    slot.result = slot.env->Step(slot.action, slot.obs);
    ASL_DEMAND(slot.obs.image.size() == static_cast<size_t>(frame_size));
    // the task's return, without training shaping (StepInfo::shaping_reward)
    slot.episode_return += slot.result.reward - slot.result.info.shaping_reward;
    slot.length += 1;
    slot.sum_v += slot.result.info.v_mps;
    slot.sum_abs_omega += std::abs(slot.result.info.omega_radps);
    slot.ended = slot.result.terminated || slot.result.truncated;
    PushFrame(slot, false);
    if (slot.ended && slot.result.truncated && !slot.result.terminated) {
      slot.final_stacked = slot.stacked;
      slot.final_state = slot.obs.state;
    }
  }

  /// Copies the policy's state input (input.state_size floats, none without --state) to out.
  void CopyStateInput(const std::vector<float>& state, float* out) const {
    if (input.state_size > 0) std::copy_n(state.data(), input.state_size, out);
  }

  void OpenCsvs(bool resuming) {
    if (options.run_dir.empty()) return;
    std::filesystem::create_directories(options.run_dir);
    const auto episodes_path = RunPath(kEpisodesFile);
    const auto updates_path = RunPath(kUpdatesFile);
    for (const char* file : {kCheckpointFile, kEpisodesFile, kUpdatesFile}) {
      internal::RemoveStaleTemporaries(options.run_dir, file);
    }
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
    for (const EnvSlot& slot : slots) c.env_rngs.push_back(internal::RngToText(slot.seed_rng));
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

  void ReportEpisode(EnvSlot& slot, int n, int64_t steps_now, double& return_sum,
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

RunSummary Trainer::Impl::Run() {
  const int n_envs = options.num_envs;
  const int t_steps = options.ppo.rollout_length;
  const size_t k = static_cast<size_t>(n_envs) * t_steps;
  const int s = input.state_size;
  images.resize(k * image_size);
  states.resize(k * s);
  actions.resize(k * 2);
  log_probs.resize(k);
  values.resize(k);
  gae.steps = t_steps;
  gae.envs = n_envs;
  gae.rewards.resize(k);
  gae.values.resize(k);
  gae.terminated.resize(k);
  gae.truncated.resize(k);
  gae.truncation_values.resize(k);
  gae.last_values.resize(n_envs);
  std::vector<float> batch_mean(static_cast<size_t>(n_envs) * 2), batch_value(n_envs);
  std::vector<float> final_images, final_states, final_mean, final_value;
  std::vector<int> truncated_envs;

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
  pool->Run(reset_all_task);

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

    // collect: one batched inference per step, the envs stepped in parallel
    internal::Agent::SetThreads(options.inference_threads);
    const auto collect_start = Clock::now();
    const std::array<float, 2> log_std = agent->log_std();
    const float stddev[2] = {std::exp(log_std[0]), std::exp(log_std[1])};
    std::normal_distribution<float> normal(0.0f, 1.0f);
    double return_sum = 0.0;
    int return_count = 0;
    bool stopped = false;
    for (int t = 0; t < t_steps; ++t) {
      if (control.CheckControl()) {
        stopped = true;
        break;
      }
      const size_t base = static_cast<size_t>(t) * n_envs;
      for (int n = 0; n < n_envs; ++n) {
        std::copy(slots[n].stacked.begin(), slots[n].stacked.end(),
                  images.begin() + (base + n) * image_size);
        CopyStateInput(slots[n].obs.state, states.data() + (base + n) * s);
      }
      agent->Act(images.data() + base * image_size, states.data() + base * s, n_envs,
                 batch_mean.data(), batch_value.data());
      for (int n = 0; n < n_envs; ++n) {
        float* a = actions.data() + (base + n) * 2;
        for (int d = 0; d < 2; ++d) a[d] = batch_mean[n * 2 + d] + stddev[d] * normal(rng);
        log_probs[base + n] =
            static_cast<float>(GaussianLogProb(&batch_mean[n * 2], log_std.data(), a, 2));
        values[base + n] = batch_value[n];
        slots[n].action.continuous = {a[0], a[1]};
      }
      pool->Run(step_task);

      // rewards, bootstrap values of truncated episodes, episode statistics
      truncated_envs.clear();
      for (int n = 0; n < n_envs; ++n) {
        const StepResult& r = slots[n].result;
        gae.rewards[base + n] = static_cast<float>(r.reward);
        gae.values[base + n] = values[base + n];
        gae.terminated[base + n] = r.terminated ? 1 : 0;
        gae.truncated[base + n] = (r.truncated && !r.terminated) ? 1 : 0;
        gae.truncation_values[base + n] = 0.0f;
        if (gae.truncated[base + n]) truncated_envs.push_back(n);
      }
      if (!truncated_envs.empty()) {
        const int count = static_cast<int>(truncated_envs.size());
        final_images.resize(static_cast<size_t>(count) * image_size);
        final_states.resize(static_cast<size_t>(count) * s);
        final_mean.resize(static_cast<size_t>(count) * 2);
        final_value.resize(count);
        for (int i = 0; i < count; ++i) {
          const EnvSlot& slot = slots[truncated_envs[i]];
          std::copy(slot.final_stacked.begin(), slot.final_stacked.end(),
                    final_images.begin() + static_cast<size_t>(i) * image_size);
          CopyStateInput(slot.final_state, final_states.data() + static_cast<size_t>(i) * s);
        }
        agent->Act(final_images.data(), final_states.data(), count, final_mean.data(),
                   final_value.data());
        for (int i = 0; i < count; ++i) {
          gae.truncation_values[base + truncated_envs[i]] = final_value[i];
        }
      }
      int64_t steps_now;
      {
        std::lock_guard lock(progress_mutex);
        live_steps += n_envs;
        steps_now = live_steps;
      }
      bool any_ended = false;
      for (int n = 0; n < n_envs; ++n) {
        if (!slots[n].ended) continue;
        any_ended = true;
        ReportEpisode(slots[n], n, steps_now, return_sum, return_count);
      }
      if (any_ended) pool->Run(reset_task);
    }
    const double collect_seconds = SecondsSince(collect_start);
    if (stopped) {
      // drop the partial rollout: the run stays at the last completed update
      std::lock_guard lock(progress_mutex);
      live_steps = progress.env_steps;
      live_episodes = progress.episodes;
      summary.stopped = true;
      summary.collect_seconds += collect_seconds;
      break;
    }

    // bootstrap values after the rollout, GAE
    std::vector<float> last_images(static_cast<size_t>(n_envs) * image_size);
    std::vector<float> last_states(static_cast<size_t>(n_envs) * s);
    for (int n = 0; n < n_envs; ++n) {
      std::copy(slots[n].stacked.begin(), slots[n].stacked.end(),
                last_images.begin() + static_cast<size_t>(n) * image_size);
      CopyStateInput(slots[n].obs.state, last_states.data() + static_cast<size_t>(n) * s);
    }
    agent->Act(last_images.data(), last_states.data(), n_envs, batch_mean.data(),
               gae.last_values.data());
    ComputeGae(gae, options.ppo.gamma, options.ppo.gae_lambda, advantages, returns);

    // learn, with both cores while the actors idle
    const double schedule_progress = double(start.env_steps) / double(options.total_steps);
    const bool transferring = !options.transfer.source_checkpoint.empty();
    const int64_t critic_warmup = transferring ? options.transfer.critic_warmup_updates : 0;
    const int64_t fresh_only = transferring ? options.transfer.fresh_only_updates : 0;
    internal::UpdateSchedule schedule;
    schedule.critic_only = start.updates < critic_warmup;
    schedule.fresh_only = start.updates < fresh_only;
    // the learning-rate warm-up starts again when the whole network starts learning after a
    // first stage that trained part of it (the options allow one of the two): the Adam state
    // of the rest is as fresh then as the first stage's was at the start
    const int64_t first_stage = critic_warmup + fresh_only;
    const int64_t warmup_update =
        start.updates < first_stage ? start.updates : start.updates - first_stage;
    schedule.clip_epsilon =
        LinearSchedule(options.ppo.clip_epsilon, options.ppo.clip_epsilon_final, schedule_progress);
    schedule.learning_rate = LinearSchedule(options.ppo.learning_rate,
                                            options.ppo.learning_rate_final, schedule_progress) *
                             WarmupFactor(warmup_update, options.ppo.learning_rate_warmup_updates);
    // the critic-only and fresh-only updates leave the trunk untouched too, and updates.csv
    // says so
    schedule.freeze_trunk = schedule.critic_only || schedule.fresh_only ||
                            (transferring && start.updates < options.transfer.freeze_trunk_updates);
    internal::RolloutView view;
    view.size = static_cast<int>(k);
    view.images = images.data();
    view.states = s > 0 ? states.data() : nullptr;
    view.actions = actions.data();
    view.log_probs = log_probs.data();
    view.advantages = advantages.data();
    view.returns = returns.data();
    view.values = values.data();
    internal::Agent::SetThreads(options.learner_threads);
    const auto update_start = Clock::now();
    std::function<void(const GradientStepStats&)> on_step;
    if (callbacks.on_gradient_step) {
      on_step = [this, update = start.updates + 1](const GradientStepStats& step) {
        GradientStepStats reported = step;
        reported.update = update;
        callbacks.on_gradient_step(reported);
      };
    }
    const internal::LearnerStats learned = agent->Update(view, schedule, rng, on_step);
    const double update_seconds = SecondsSince(update_start);

    // bookkeeping
    UpdateStats u;
    {
      std::lock_guard lock(progress_mutex);
      progress.updates += 1;
      progress.env_steps = live_steps;
      progress.episodes = live_episodes;
      progress.elapsed_s += collect_seconds + update_seconds;
      u.update = progress.updates;
      u.env_steps = progress.env_steps;
      u.episodes = progress.episodes;
    }
    const double learner_flops = 3.0 * flops_per_sample * double(learned.samples);
    u.policy_loss = learned.policy_loss;
    u.value_loss = learned.value_loss;
    u.entropy = learned.entropy;
    u.clip_epsilon = schedule.clip_epsilon;
    u.learning_rate = schedule.learning_rate;
    u.approx_kl = learned.approx_kl;
    u.clip_fraction = learned.clip_fraction;
    u.explained_variance = learned.explained_variance;
    u.grad_norm = learned.grad_norm;
    u.nan_restored = learned.nan_restored;
    u.trunk_frozen = schedule.freeze_trunk;
    u.mean_return =
        return_count > 0 ? return_sum / return_count : std::numeric_limits<double>::quiet_NaN();
    u.steps_per_s = double(k) / (collect_seconds + update_seconds);
    u.collect_steps_per_s = double(k) / collect_seconds;
    u.learner_gflops = learner_flops / update_seconds / 1e9;
    summary.collect_seconds += collect_seconds;
    summary.update_seconds += update_seconds;
    summary.steps_this_run += static_cast<int64_t>(k);
    if (learned.nan_restored) ++summary.nan_restored_updates;
    summary.learner_gflops += learner_flops;  // divided at the end
    if (updates_csv.is_open()) {
      updates_csv << u.update << ',' << u.env_steps << ',' << u.episodes << ',' << u.policy_loss
                  << ',' << u.value_loss << ',' << u.entropy << ',' << u.clip_epsilon << ','
                  << u.learning_rate << ',' << u.approx_kl << ',' << u.clip_fraction << ','
                  << u.explained_variance << ',' << u.grad_norm << ',' << int(u.nan_restored) << ','
                  << int(u.trunk_frozen) << ',' << u.mean_return << ',' << u.steps_per_s << ','
                  << u.collect_steps_per_s << ',' << u.learner_gflops << '\n';
      updates_csv.flush();
    }
    if (callbacks.on_update) callbacks.on_update(u);
    if (u.update % options.checkpoint_every_updates == 0 ||
        internal::KeepsCheckpointAt(options, u.update)) {
      WriteCheckpoint(u.update);
    }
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

Trainer::Trainer(const TrainerOptions& options_in, EnvFactory make_env, TrainerCallbacks callbacks)
    : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.options = options_in;
  im.make_env = std::move(make_env);
  im.callbacks = std::move(callbacks);
  ThrowUnless(static_cast<bool>(im.make_env), "Trainer: no environment factory given");

  // resume: the run's identity (network, observation, PPO, seed) comes from its checkpoint
  std::optional<Checkpoint> resume_from;
  if (im.options.resume && !im.options.run_dir.empty()) {
    const auto path = std::filesystem::path(im.options.run_dir) / kCheckpointFile;
    if (std::filesystem::exists(path)) {
      resume_from = LoadCheckpoint(path);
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
  }
  Validate(im.options);
  const TrainerOptions& o = im.options;
  im.rng.seed(o.seed);

  // the envs, each created on its home thread
  im.pool = std::make_unique<internal::WorkerPool>(std::min(o.actor_threads, o.num_envs));
  im.slots.resize(o.num_envs);
  im.pool->Run([&](int worker) {
    for (int n = worker; n < o.num_envs; n += im.pool->workers()) {
      im.slots[n].env = im.make_env(n);
      ThrowUnless(im.slots[n].env != nullptr, "Trainer: the env factory returned no env");
    }
  });
  im.env_spec = im.slots[0].env->observation_spec();
  im.recorded_env = im.slots[0].env->recorded_options();
  for (int n = 1; n < o.num_envs; ++n) {
    ThrowUnless(im.slots[n].env->observation_spec() == im.env_spec,
                "Trainer: env " + std::to_string(n) +
                    " has a different observation spec from env 0 (all envs must match)");
  }
  im.frame_size = im.env_spec.image_size();
  im.image_size = im.frame_size * o.observation.frame_stack;
  im.input = {.channels = im.env_spec.channels * o.observation.frame_stack,
              .height = im.env_spec.height,
              .width = im.env_spec.width,
              .state_size = o.observation.use_state ? im.env_spec.state_size : 0};
  for (int n = 0; n < o.num_envs; ++n) {
    EnvSlot& slot = im.slots[n];
    slot.obs.Resize(im.env_spec);
    slot.stacked.assign(static_cast<size_t>(im.image_size), 0.0f);
    slot.seed_rng.seed(internal::EnvSeed(o.seed, n));
  }

  // the network: fresh, resumed or transferred
  im.agent = std::make_unique<internal::Agent>(o.network, o.ppo, im.input, im.rng());
  im.flops_per_sample = static_cast<double>(im.agent->Describe().flops);
  if (resume_from) {
    const std::string source = (std::filesystem::path(o.run_dir) / kCheckpointFile).string();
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
  if (!o.transfer.source_checkpoint.empty() && o.transfer.fresh_only_updates > 0) {
    im.agent->SetFreshTensors(internal::FreshTensors(o.transfer));
  }
  im.live_steps = im.progress.env_steps;
  im.live_episodes = im.progress.episodes;
  im.OpenCsvs(im.resumed);
}

Trainer::~Trainer() { impl_->control.Shutdown(); }

RunSummary Trainer::Run() { return impl_->Run(); }

void Trainer::Start() {
  impl_->control.Start([this] { return impl_->Run(); });
}

RunSummary Trainer::Wait() { return impl_->control.Wait(); }

RunSummary Trainer::Stop() {
  RequestStop();
  return Wait();
}

void Trainer::Pause() { impl_->control.Pause(); }
void Trainer::Continue() { impl_->control.Continue(); }
void Trainer::RequestStop() { impl_->control.RequestStop(); }
bool Trainer::paused() const { return impl_->control.paused(); }

TrainingProgress Trainer::progress() const {
  std::lock_guard lock(impl_->progress_mutex);
  return impl_->progress;
}

const TrainerOptions& Trainer::options() const { return impl_->options; }
const NetworkInput& Trainer::network_input() const { return impl_->input; }
NetworkSummary Trainer::network_summary() const { return impl_->agent->Describe(); }
const TransferReport& Trainer::transfer_report() const { return impl_->transfer; }
bool Trainer::resumed() const { return impl_->resumed; }

void Trainer::SaveCheckpoint(const std::filesystem::path& path) const {
  ASL_DEMAND(!impl_->control.started());
  asl::rl::SaveCheckpoint(path, impl_->MakeCheckpoint());
}

}  // namespace asl::rl
