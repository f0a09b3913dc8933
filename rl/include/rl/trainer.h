#pragma once

#include <cstdint>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>

#include "rl/checkpoint.h"
#include "rl/env.h"
#include "rl/network.h"
#include "rl/options.h"

/// @file
/// The PPO/RPPO trainer (the paper's Algorithm 1) over N environments.
///
/// One update: every env takes `rollout_length` steps (one batched inference per step, the
/// envs stepped in parallel by `actor_threads` threads, torch on `inference_threads`), GAE is
/// computed, then the learner (torch on `learner_threads` threads, the actors idle) takes
/// `num_minibatches` gradient steps on minibatches drawn with repetition from the K stored
/// samples (or `epochs` passes), with ε and the learning rate decaying linearly over
/// `total_steps`.
///
/// Files in `run_dir` (when set): `checkpoint.ckpt` (atomic, every `checkpoint_every_updates`
/// updates and at the end or on stop), `episodes.csv` and `updates.csv` (one row per episode /
/// update, appended; on resume the rows after the checkpoint are dropped, so the curve has no
/// duplicates, and so are a partial last row and stale temporaries of an atomic write that a
/// crash or SIGKILL left behind).
///
/// Threading: construct and query from one thread; `Run()` blocks, or `Start()` runs it on an
/// internal thread. `Pause()`, `Continue()`, `RequestStop()` and `progress()` are thread-safe.
/// The callbacks are called on the training thread: keep them short, copy what you need.

namespace asl::rl {

/// One finished episode.
struct EpisodeStats {
  int64_t episode = 0;                ///< 0-based index over the run
  int64_t env_steps = 0;              ///< total env steps of the run when it ended
  int64_t update = 0;                 ///< completed updates when it ended
  int env_index = 0;                  ///< which env
  double episode_return = 0.0;        ///< undiscounted sum of rewards, less their shaping
  int length = 0;                     ///< steps
  bool collision = false;             ///< ended by a collision
  bool truncated = false;             ///< ended by the time limit
  double mean_v_mps = 0.0;            ///< mean applied forward velocity
  double mean_abs_omega_radps = 0.0;  ///< mean |applied yaw rate|
};

/// One finished update.
struct UpdateStats {
  int64_t update = 0;     ///< 1-based
  int64_t env_steps = 0;  ///< total after this update
  int64_t episodes = 0;   ///< total finished episodes
  double policy_loss = 0.0;
  double value_loss = 0.0;
  double entropy = 0.0;
  double clip_epsilon = 0.0;   ///< ε used
  double learning_rate = 0.0;  ///< Adam step size used
  double approx_kl = 0.0;
  double clip_fraction = 0.0;
  double explained_variance = 0.0;
  double grad_norm = 0.0;  ///< mean gradient norm before clipping
  /// A loss or gradient was not finite: the update was stopped and the weights and Adam state
  /// restored to those before it (the rollout is dropped, training goes on with the next one).
  bool nan_restored = false;
  bool trunk_frozen = false;  ///< the conv trunk was frozen (transfer warm-up)
  double mean_return =
      0.0;  ///< mean return of the episodes finished during this rollout (NaN: none)
  double steps_per_s = 0.0;          ///< env steps / (collection + update) seconds of this update
  double collect_steps_per_s = 0.0;  ///< env steps / collection seconds of this update
  double learner_gflops = 0.0;       ///< counted FLOPs (3 × forward) / update seconds
};

/// One gradient step of an update in progress: the learner's live trace, so that a GUI has
/// something new to draw while the actors idle (about half of each update).
struct GradientStepStats {
  int64_t update = 0;        ///< the update in progress (1-based, as UpdateStats::update)
  int step = 0;              ///< this gradient step within it (1-based)
  int steps_in_update = 0;   ///< gradient steps the update will take
  double policy_loss = 0.0;  ///< clipped surrogate loss of this minibatch
  double value_loss = 0.0;   ///< value loss of this minibatch
  double entropy = 0.0;      ///< mean entropy of the policy on this minibatch
  double approx_kl = 0.0;    ///< of this minibatch
  double grad_norm = 0.0;    ///< before clipping
};

/// Totals of a `Run()`.
struct RunSummary {
  TrainingProgress progress;         ///< at the end
  bool stopped = false;              ///< ended by RequestStop() before total_steps
  int64_t steps_this_run = 0;        ///< env steps collected by this Run (not before a resume)
  double collect_seconds = 0.0;      ///< collection (stepping + inference)
  double update_seconds = 0.0;       ///< learner
  double env_steps_per_s = 0.0;      ///< end to end: steps / (collect + update)
  double collect_steps_per_s = 0.0;  ///< collection only: steps / collect
  double learner_gflops = 0.0;       ///< learner FLOPs / update seconds
  int64_t nan_restored_updates = 0;  ///< updates stopped and restored (UpdateStats::nan_restored)
};

/// Callbacks, called on the training thread. Any may be empty.
struct TrainerCallbacks {
  std::function<void(const EpisodeStats&)> on_episode;
  std::function<void(const UpdateStats&)> on_update;
  /// After each applied gradient step of a PPO update, before the update's on_update. If a
  /// later minibatch of the same update blows up (UpdateStats::nan_restored), the steps already
  /// reported are undone: their losses were measured, but the weights are those before the
  /// update. D3QN does not call it: it learns between env steps, so its env trace never pauses.
  std::function<void(const GradientStepStats&)> on_gradient_step;
};

class Trainer {
 public:
  static constexpr const char* kCheckpointFile = "checkpoint.ckpt";
  static constexpr const char* kEpisodesFile = "episodes.csv";
  static constexpr const char* kUpdatesFile = "updates.csv";

  /// Validates the options, creates the N envs (on their worker threads) and the network, then
  /// - resumes from `run_dir/checkpoint.ckpt` when `options.resume` is set and it exists (the
  ///   network, observation and PPO options are then taken from the checkpoint; total_steps,
  ///   threads and checkpoint interval from `options`), or
  /// - copies matching tensors from `options.transfer.source_checkpoint` (transfer learning,
  ///   fresh optimiser), or
  /// - initialises from `options.seed`.
  /// @throws InputError for bad options, a bad checkpoint, or envs with differing specs.
  Trainer(const TrainerOptions& options, EnvFactory make_env, TrainerCallbacks callbacks = {});
  /// Requests a stop and joins the training thread, if any.
  ~Trainer();
  Trainer(const Trainer&) = delete;
  Trainer& operator=(const Trainer&) = delete;

  /// Trains until total_steps or RequestStop() (which takes effect within one update: a
  /// partial rollout is dropped, an update in progress finishes), then writes the checkpoint.
  /// Blocks. @throws what an Env or the file writes throw.
  RunSummary Run();

  /// Runs `Run()` on an internal thread; then use Wait() (or Stop()).
  void Start();
  /// Waits for the thread of Start(); rethrows its exception, if any.
  RunSummary Wait();
  /// RequestStop() then Wait().
  RunSummary Stop();

  void Pause();        ///< collection waits at the next step (thread-safe)
  void Continue();     ///< undoes Pause() (thread-safe)
  void RequestStop();  ///< thread-safe; also wakes a paused trainer
  bool paused() const;

  /// Progress at the last completed update (thread-safe).
  TrainingProgress progress() const;
  /// The options in force (after a resume: those of the checkpoint, see the constructor).
  const TrainerOptions& options() const;
  /// What the network is built for.
  const NetworkInput& network_input() const;
  NetworkSummary network_summary() const;
  /// Filled when the run started from a transfer source (copied 0 otherwise).
  const TransferReport& transfer_report() const;
  /// True when the constructor resumed from a checkpoint.
  bool resumed() const;

  /// Writes the state at the last completed update. @pre not running.
  void SaveCheckpoint(const std::filesystem::path& path) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Process settings for training, called once at start-up by the CLI and the GUI: glibc malloc
/// keeps big blocks instead of mmapping and trimming them (mallopt M_MMAP_THRESHOLD and
/// M_TRIM_THRESHOLD at 1 GiB), which made PPO updates 2.7× faster.
void PrepareProcessForTraining();

/// GFLOP/s of a plain n×n float matrix product through torch (the same BLAS the learner uses)
/// on `threads` threads, measured now for at least `min_seconds`: the baseline of learner_gflops.
double MeasureSgemmGflops(int threads, int size = 512, double min_seconds = 0.3);

}  // namespace asl::rl
